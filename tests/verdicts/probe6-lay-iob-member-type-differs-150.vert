// A matched block whose member has a different type in each stage is a link error. GLSL 1.50 §4.3.7
// mesa: reject: error: definitions of interface block `V' do not match
#version 150
out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
