// A uniform block `packed` in one stage, default (`shared`) in the other. GLSL 3.30 §4.3.7
// mesa: reject: error: definitions of uniform block `B' do not match
#version 330
uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
