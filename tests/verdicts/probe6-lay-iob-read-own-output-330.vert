// A vertex shader may read back a member of its own output block. GLSL 3.30 §4.3.6
// mesa: accept
#version 330
out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vout.a * 0.5; }
