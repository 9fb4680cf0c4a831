// Two functions that call each other through a prototype: static recursion is an error (GLSL §6.1)
// mesa: reject: 0:0(0): error: function `float f(float)' has static recursion
#version 410
out vec4 c;
float g(float x);
float f(float x) { return x <= 0.0 ? 0.0 : g(x - 1.0); }
float g(float x) { return f(x * 0.5); }
void main() { c = vec4(f(2.0)); }
