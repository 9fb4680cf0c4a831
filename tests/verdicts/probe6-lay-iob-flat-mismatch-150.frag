// A block member `flat` in one stage and smooth in the other: interpolation must match before 4.30. GLSL 1.50 §4.3.9
// mesa: reject: error: definitions of interface block `V' do not match
#version 150
in V { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
