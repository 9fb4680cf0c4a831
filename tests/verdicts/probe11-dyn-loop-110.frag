// an array of samplers indexed by a loop counter in GLSL 1.10. GLSL 1.10 §4.1.7
// mesa: accept
#version 110
uniform sampler2D s[3];
uniform vec2 q;
void main() { vec4 a = vec4(0.0); for (int i = 0; i < 3; i++) a += texture2D(s[i], q); gl_FragColor = a; }
