// `gl_Position = ivec4(1);` converts ivec4 to vec4 implicitly (§4.1.10). GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 330
void main() {
    gl_Position = ivec4(1);
}
