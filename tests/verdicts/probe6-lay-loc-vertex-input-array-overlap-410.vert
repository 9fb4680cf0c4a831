// A vec4[3] vertex input at 1 (1..3) and a vec4 input at 3 overlap. GLSL 4.10 §4.3.8.1
// mesa: accept
#version 410
layout(location = 1) in vec4 a[3];
layout(location = 3) in vec4 p;
void main() { gl_Position = a[0] + a[2] + p; }
