// A block name is not a type name: `B x;` is an error. GLSL 1.40 §4.3.5
// mesa: reject: 0:5(1): error: syntax error, unexpected NEW_IDENTIFIER, expecting end of file
#version 140
uniform B { vec4 a; };
B x;
out vec4 color;
void main() { color = a; }
