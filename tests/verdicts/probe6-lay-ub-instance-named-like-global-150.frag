// A block instance named like a global variable is a redeclaration. GLSL 1.50 §4.3.7
// mesa: reject: 0:5(23): error: syntax error, unexpected IDENTIFIER, expecting ';'
#version 150
uniform float b;
uniform B { vec4 a; } b;
out vec4 color;
void main() { color = b.a; }
