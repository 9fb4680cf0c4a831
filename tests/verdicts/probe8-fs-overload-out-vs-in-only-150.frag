// Two functions that differ only in an `in` versus `out` parameter qualifier: an error (GLSL §6.1.1)
// mesa: reject: 0:6(6): error: function `f' parameter `x' qualifiers don't match prototype
#version 150
out vec4 c;
void f(in float x) { }
void f(out float x) { x = 1.0; }
void main() { float a = 0.5; f(a); c = vec4(a); }
