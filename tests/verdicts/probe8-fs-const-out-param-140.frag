// A `const out` parameter: const may only combine with `in` (GLSL §6.1.1 "Function Calling Conventions")
// mesa: reject: 0:5(18): error: `const' may not be applied to `out' or `inout' function parameters
#version 140
out vec4 c;
void f(const out float x) { }
void main() { float a = 0.5; f(a); c = vec4(a); }
