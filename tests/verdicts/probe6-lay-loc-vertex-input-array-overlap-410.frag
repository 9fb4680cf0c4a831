// A vec4[3] vertex input at 1 (1..3) and a vec4 input at 3 overlap. GLSL 4.10 §4.3.8.1
// mesa: accept
#version 410

out vec4 color;
void main() { color = vec4(1.0); }
