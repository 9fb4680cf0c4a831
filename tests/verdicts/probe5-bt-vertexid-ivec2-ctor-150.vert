// gl_VertexID and gl_InstanceID in an ivec2 constructor. GLSL 1.50 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 150
void main() {
    ivec2 p = ivec2(gl_VertexID, gl_InstanceID);
    gl_Position = vec4(vec2(p), 0.0, 1.0);
}
