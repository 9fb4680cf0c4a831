// A prototype with `inout` and a definition with `out`: the qualifiers must match (GLSL §6.1.1)
// mesa: reject: 0:5(6): error: function `f' parameter `x' qualifiers don't match prototype
#version 120
void f(inout float x);
void f(out float x) { x = 1.0; }
void main() { float a = 0.5; f(a); gl_FragColor = vec4(a); }
