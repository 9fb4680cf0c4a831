// One variable passed to two `inout` parameters of one call: allowed, copy-out order is undefined (GLSL 3.30 §6.1.1)
// mesa: accept
#version 330
out vec4 c;
uniform float u;
void f(inout float a, inout float b) { a += 0.25; b += 0.5; }
void main() { float x = u; f(x, x); c = vec4(x); }
