// An output block array of 2 and an input block array of 3 is a link error. GLSL 1.50 §4.3.7
// mesa: reject: error: definitions of interface block `V' do not match
#version 150
out V { vec4 a; } vout[2];
void main() { vout[0].a = vec4(1.0); vout[1].a = vec4(0.5); gl_Position = vec4(0.0); }
