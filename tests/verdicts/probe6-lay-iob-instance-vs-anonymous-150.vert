// An output block with an instance name matched by an input block without one. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
