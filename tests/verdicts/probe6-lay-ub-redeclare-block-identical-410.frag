// An identical redeclaration of an anonymous uniform block. GLSL 4.10 §4.3.7
// mesa: reject: 0:0(0): error: `a' redeclared
#version 410
uniform B { vec4 a; };
uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
