// A matched block whose members come in a different order is a link error. GLSL 3.30 §4.3.7
// mesa: reject: error: definitions of interface block `V' do not match
#version 330
out V { vec4 a; vec4 b; } vout;
void main() { vout.a = vec4(1.0); vout.b = vec4(0.5); gl_Position = vec4(0.0); }
