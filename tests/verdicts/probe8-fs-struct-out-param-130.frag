// A struct `out` parameter (GLSL §6.1.1)
// mesa: accept
#version 130
struct S { float a; float b; };
uniform float u;
void f(out S s) { s = S(u, u * 2.0); }
void main() { S s; f(s); gl_FragColor = vec4(s.a + s.b); }
