// `return;` in a function that returns float: a return without a value in a non-void function (GLSL §6.4 "Jumps")
// mesa: reject: 0:6(33): error: `return' with no value, in function f returning non-void
#version 400
out vec4 c;
uniform float u;
float f(float x) { if (x > 1.0) return; return x; }
void main() { c = vec4(f(u)); }
