// `v.yy` passed to an `inout vec2` parameter: not an l-value (GLSL §6.1.1)
// mesa: reject: 0:6(37): error: function parameter 'inout x' is not an lvalue
#version 330
out vec4 c;
void f(inout vec2 x) { x *= 0.5; }
void main() { vec2 v = vec2(1.0); f(v.yy); c = vec4(v, 0.0, 1.0); }
