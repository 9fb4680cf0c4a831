// A local variable may hide a member of an anonymous block (it is a global). GLSL 3.30 §4.2.2
// mesa: accept
#version 330
uniform B { vec4 x; };
out vec4 color;
void main() { vec4 y = x; { vec4 x = y * 2.0; color = x; } }
