// A block member `flat` in one stage and smooth in the other: interpolation must match before 4.30. GLSL 1.50 §4.3.9
// mesa: reject: error: definitions of interface block `V' do not match
#version 150
out V { flat vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
