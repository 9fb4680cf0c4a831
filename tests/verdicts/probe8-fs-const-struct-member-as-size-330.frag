// An array sized by an int member of a const struct `s.n` (GLSL §4.3.3 "Constant Expressions")
// mesa: accept
#version 330
out vec4 c;
struct S { float a; int n; };
const S s = S(0.5, 3);
uniform float u[s.n];
void main() { c = vec4(u[2] + s.a); }
