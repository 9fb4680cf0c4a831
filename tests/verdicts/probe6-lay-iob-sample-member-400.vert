// A `sample` member of an interface block in 4.00. GLSL 4.00 §4.3.7
// mesa: accept
#version 400
out V { sample vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
