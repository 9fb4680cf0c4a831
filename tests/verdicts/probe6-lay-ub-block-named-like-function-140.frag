// A block named like a function. GLSL 1.40 §4.3.5 (a block name is not to be used for a function)
// mesa: reject: 0:5(9): error: syntax error, unexpected IDENTIFIER
#version 140
float B() { return 1.0; }
uniform B { vec4 a; };
out vec4 color;
void main() { color = a * B(); }
