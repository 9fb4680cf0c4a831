// An array sized by `N * 2 - 1` of a `const int N` (GLSL §4.3.3 "Constant Expressions")
// mesa: accept
#version 110
const int N = 2;
uniform float u[N * 2 - 1];
void main() { gl_FragColor = vec4(u[2]); }
