// A matched block whose member has a different type in each stage is a link error. GLSL 1.50 §4.3.7
// mesa: reject: error: definitions of interface block `V' do not match
#version 150
in V { vec3 a; } vin;
out vec4 color;
void main() { color = vec4(vin.a, 1.0); }
