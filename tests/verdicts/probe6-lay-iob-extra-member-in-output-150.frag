// An output block with an extra member that the input block lacks is a link error. GLSL 1.50 §4.3.7
// mesa: reject: error: definitions of interface block `V' do not match
#version 150
in V { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
