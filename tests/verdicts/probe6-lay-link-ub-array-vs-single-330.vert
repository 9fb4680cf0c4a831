// A uniform block array in one stage and a single instance in the other. GLSL 3.30 §4.3.7
// mesa: reject: error: definitions of uniform block `B' do not match
#version 330
uniform B { vec4 x; } b[2];
void main() { gl_Position = b[1].x; }
