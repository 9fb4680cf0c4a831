// An output block array of 2 and an input block array of 3 is a link error. GLSL 1.50 §4.3.7
// mesa: reject: error: definitions of interface block `V' do not match
#version 150
in V { vec4 a; } vin[3];
out vec4 color;
void main() { color = vin[0].a + vin[2].a; }
