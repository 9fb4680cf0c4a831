// elements of a sampler array chosen by a loop counter passed to a user function in GLSL 1.10. GLSL 1.10 §4.1.7
// mesa: accept
#version 110
uniform sampler2D s[2];
uniform vec2 q;
vec4 look(sampler2D t) { return texture2D(t, q); }
void main() { vec4 a = vec4(0.0); for (int i = 0; i < 2; i++) a += look(s[i]); gl_FragColor = a; }
