// `v.xx` passed to an `out vec2` parameter: a swizzle that repeats a component is not an l-value (GLSL §5.8 "Assignments", §6.1.1)
// mesa: reject: 0:5(37): error: function parameter 'out x' is not an lvalue
#version 110
void f(out vec2 x) { x = vec2(1.0, 0.5); }
void main() { vec2 v = vec2(0.0); f(v.xx); gl_FragColor = vec4(v, 0.0, 1.0); }
