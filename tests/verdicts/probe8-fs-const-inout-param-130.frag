// A `const inout` parameter: const may only combine with `in` (GLSL §6.1.1)
// mesa: reject: 0:4(20): error: `const' may not be applied to `out' or `inout' function parameters
#version 130
void f(const inout float x) { }
void main() { float a = 0.5; f(a); gl_FragColor = vec4(a); }
