// Arrays of interface blocks of the same size in both stages. GLSL 4.00 §4.3.7
// mesa: accept
#version 400
out V { vec4 a; } vout[2];
void main() { vout[0].a = vec4(1.0); vout[1].a = vec4(0.5); gl_Position = vec4(0.0); }
