// A block member `noperspective` in one stage and `smooth` in the other. GLSL 4.10 §4.3.9
// mesa: reject: error: definitions of interface block `V' do not match
#version 410
out V { noperspective vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
