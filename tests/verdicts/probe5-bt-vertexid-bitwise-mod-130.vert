// gl_VertexID in int bitwise and modulus operators (§5.9). GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void main() {
    int k = (gl_VertexID & 1) + gl_VertexID % 3 + (gl_VertexID >> 1);
    gl_Position = vec4(float(k));
}
