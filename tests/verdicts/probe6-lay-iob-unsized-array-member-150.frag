// An unsized array member of an output block is an error. GLSL 1.50 §4.3.7
// mesa: accept
#version 150

out vec4 color;
void main() { color = vec4(1.0); }
