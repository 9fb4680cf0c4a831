// An output block with an extra member that the input block lacks is a link error. GLSL 1.50 §4.3.7
// mesa: reject: error: definitions of interface block `V' do not match
#version 150
out V { vec4 a; vec4 b; } vout;
void main() { vout.a = vec4(1.0); vout.b = vec4(0.5); gl_Position = vec4(0.0); }
