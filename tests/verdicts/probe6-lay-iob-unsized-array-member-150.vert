// An unsized array member of an output block is an error. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
out V { vec4 a[]; } vout;
void main() { vout.a[0] = vec4(1.0); gl_Position = vec4(0.0); }
