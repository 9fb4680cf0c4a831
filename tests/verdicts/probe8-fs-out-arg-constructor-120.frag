// A constructor `vec2(a)` passed to an `out vec2` parameter: not an l-value (GLSL §6.1.1)
// mesa: accept
#version 120
void f(out vec2 x) { x = vec2(0.5); }
void main() { float a = 0.0; f(vec2(a)); gl_FragColor = vec4(a); }
