// `v.yx` passed to an `out vec2` parameter: a swizzle without repeats is an l-value (GLSL §5.8, §6.1.1)
// mesa: accept
#version 110
void f(out vec2 x) { x = vec2(1.0, 0.5); }
void main() { vec2 v = vec2(0.0); f(v.yx); gl_FragColor = vec4(v, 0.0, 1.0); }
