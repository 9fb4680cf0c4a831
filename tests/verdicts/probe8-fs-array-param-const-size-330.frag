// An array parameter sized by a `const int` (GLSL §4.1.9 "Arrays": sizes are integral constant expressions)
// mesa: accept
#version 330
out vec4 c;
const int N = 2;
uniform float u[N];
float f(float a[N]) { return a[0] + a[N - 1]; }
void main() { c = vec4(f(u)); }
