// `shared` as a variable name in 4.10 (a keyword from 4.30 compute shaders). GLSL 4.10 §3.6
// mesa: accept
#version 410
out vec4 color;
void main() { float shared = 1.0; color = vec4(shared); }
