// A uniform block with an instance name in one stage and none in the other. GLSL 3.30 §4.3.7
// mesa: reject: error: definitions of uniform block `B' do not match
#version 330
uniform B { vec4 x; } a;
void main() { gl_Position = a.x; }
