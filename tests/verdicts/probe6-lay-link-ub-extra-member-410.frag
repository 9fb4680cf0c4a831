// A block with an extra trailing member in one stage. GLSL 4.10 §4.3.7
// mesa: reject: error: definitions of uniform block `B' do not match
#version 410
uniform B { vec4 a; float f; };
out vec4 color;
void main() { color = a * f; }
