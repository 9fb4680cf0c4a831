// A constructor `vec2(a)` passed to an `out vec2` parameter: not an l-value (GLSL §6.1.1)
// mesa: accept
#version 330
out vec4 c;
void f(out vec2 x) { x = vec2(0.5); }
void main() { float a = 0.0; f(vec2(a)); c = vec4(a); }
