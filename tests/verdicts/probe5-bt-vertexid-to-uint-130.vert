// uint(gl_VertexID): an int-to-uint constructor. GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void main() {
    uint u = uint(gl_VertexID);
    gl_Position = vec4(float(u));
}
