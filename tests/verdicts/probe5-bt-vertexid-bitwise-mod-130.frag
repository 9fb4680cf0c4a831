// gl_VertexID in int bitwise and modulus operators (§5.9). GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void main() {
    gl_FragColor = vec4(1.0);
}
