// Without an instance name the block name does not qualify members: `B.a` is an error. GLSL 1.40 §4.3.5
// mesa: reject: 0:6(23): error: `B' undeclared
#version 140
uniform B { vec4 a; };
out vec4 color;
void main() { color = B.a; }
