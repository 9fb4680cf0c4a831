// A uniform block instance cannot be assigned to a local: a block is not a type. GLSL 1.50 §4.3.7
// mesa: reject: 0:6(17): error: syntax error, unexpected NEW_IDENTIFIER, expecting ',' or ';'
#version 150
uniform B { vec4 a; } b;
out vec4 color;
void main() { B x = b; color = x.a; }
