// An array member of an interface block. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
out V { vec4 a[3]; } vout;
void main() { vout.a[0] = vec4(1.0); vout.a[1] = vec4(0.0); vout.a[2] = vec4(0.5); gl_Position = vec4(0.0); }
