// A uniform block `std140` in one stage and `shared` in the other: definitions must match. GLSL 1.40 §4.3.5
// mesa: reject: error: definitions of uniform block `B' do not match
#version 140
layout(std140) uniform B { vec4 a; };
void main() { gl_Position = a; }
