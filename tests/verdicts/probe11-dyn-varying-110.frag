// an array of samplers indexed by a value computed from a varying in GLSL 1.10. GLSL 1.10 §4.1.7
// mesa: accept
#version 110
uniform sampler2D s[2];
uniform vec2 q;
void main() { gl_FragColor = texture2D(s[int(q.x * 2.0)], q); }
