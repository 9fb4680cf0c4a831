// A literal passed to an `out` parameter: `out` arguments must be l-values (GLSL §6.1.1 "Function Calling Conventions")
// mesa: reject: 0:6(17): error: function parameter 'out x' is not an lvalue
#version 140
out vec4 c;
void f(out float x) { x = 1.0; }
void main() { f(0.5); c = vec4(0.5); }
