// Blocks with the same name but different members in the two stages. GLSL 1.50 §4.3.7
// mesa: reject: error: definitions of uniform block `B' do not match
#version 150
uniform B { vec4 x; };
void main() { gl_Position = x; }
