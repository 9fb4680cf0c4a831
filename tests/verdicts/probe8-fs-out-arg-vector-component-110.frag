// A single vector component `v.y` passed to an `out float` parameter: an l-value (GLSL §6.1.1)
// mesa: accept
#version 110
void f(out float x) { x = 0.5; }
void main() { vec2 v = vec2(0.0); f(v.y); gl_FragColor = vec4(v, 0.0, 1.0); }
