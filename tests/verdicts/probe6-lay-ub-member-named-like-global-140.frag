// A member of an anonymous block has global scope: it clashes with a uniform of the same name. GLSL 1.40 §4.3.5
// mesa: reject: 0:0(0): error: `x' redeclared
#version 140
uniform vec4 x;
uniform B { vec4 x; };
out vec4 color;
void main() { color = x; }
