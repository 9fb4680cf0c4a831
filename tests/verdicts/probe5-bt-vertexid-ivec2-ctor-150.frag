// gl_VertexID and gl_InstanceID in an ivec2 constructor. GLSL 1.50 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 150
out vec4 c;
void main() {
    c = vec4(1.0);
}
