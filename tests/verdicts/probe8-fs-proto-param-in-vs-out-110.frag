// A prototype with an `in` parameter and a definition with `out`: the qualifiers must match (GLSL §6.1.1 "Function Calling Conventions")
// mesa: reject: 0:5(6): error: function `f' parameter `x' qualifiers don't match prototype
#version 110
void f(in float x);
void f(out float x) { x = 1.0; }
void main() { float a = 0.5; f(a); gl_FragColor = vec4(a); }
