// `const int n = int(sqrt(16.0));` used as an array size: a built-in function call with constant arguments is a constant expression (GLSL §4.3.3 "Constant Expressions")
// mesa: accept
#version 330
out vec4 c;
const int n = int(sqrt(16.0));
uniform float u[n];
void main() { c = vec4(u[3]); }
