// A `flat int` member of an interface block. GLSL 1.50 §4.3.7, §4.3.9
// mesa: accept
#version 150
out V { flat int i; vec4 a; } vout;
void main() { vout.i = 2; vout.a = vec4(1.0); gl_Position = vec4(0.0); }
