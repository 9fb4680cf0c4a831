// An `out float a[2]` parameter written element by element (GLSL 1.30 §6.1.1)
// mesa: accept
#version 130
uniform float u;
void f(out float a[2]) { a[0] = u; a[1] = u * 0.5; }
void main() { float a[2]; f(a); gl_FragColor = vec4(a[0] + a[1]); }
