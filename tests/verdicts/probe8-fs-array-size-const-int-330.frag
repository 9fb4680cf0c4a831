// An array sized by a `const int` (GLSL §4.1.9 "Arrays": the size is an integral constant expression)
// mesa: accept
#version 330
out vec4 c;
const int N = 3;
uniform float u[N];
void main() { c = vec4(u[N - 1]); }
