// A global declared after an anonymous block, named like one of its members. GLSL 3.30 §4.3.7
// mesa: reject: 0:5(6): error: `x' redeclared
#version 330
uniform B { vec4 x; };
vec4 x = vec4(1.0);
out vec4 color;
void main() { color = x; }
