// `v.xx` passed to an `out vec2` parameter: a swizzle that repeats a component is not an l-value (GLSL §5.8 "Assignments", §6.1.1)
// mesa: reject: 0:6(37): error: function parameter 'out x' is not an lvalue
#version 410
out vec4 c;
void f(out vec2 x) { x = vec2(1.0, 0.5); }
void main() { vec2 v = vec2(0.0); f(v.xx); c = vec4(v, 0.0, 1.0); }
