// An output block array against a single input block is a link error. GLSL 3.30 §4.3.7
// mesa: reject: error: definitions of interface block `V' do not match
#version 330
in V { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
