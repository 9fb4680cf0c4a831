// A matched block whose member has a different name is a link error. GLSL 4.10 §4.3.7
// mesa: reject: error: definitions of interface block `V' do not match
#version 410
in V { vec4 b; } vin;
out vec4 color;
void main() { color = vin.b; }
