// A uniform block with its members in a different order in each stage. GLSL 3.30 §4.3.7
// mesa: reject: error: definitions of uniform block `B' do not match
#version 330
uniform B { vec4 b; vec4 a; };
out vec4 color;
void main() { color = a + b; }
