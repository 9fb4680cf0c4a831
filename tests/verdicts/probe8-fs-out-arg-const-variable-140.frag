// A `const float` passed to an `out` parameter: constants are not l-values (GLSL §4.3.2 "Constant Qualifier", §6.1.1)
// mesa: reject: 0:7(17): error: function parameter 'out x' is not an lvalue
#version 140
out vec4 c;
const float k = 0.5;
void f(out float x) { x = 1.0; }
void main() { f(k); c = vec4(k); }
