// A block member `centroid` in one stage only. GLSL 1.50 §4.3.7
// mesa: reject: error: definitions of interface block `V' do not match
#version 150
out V { centroid vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
