// A block named like a global variable. GLSL 3.30 §4.3.7 (use of a block name for a global variable name is reserved)
// mesa: reject: 0:5(9): error: syntax error, unexpected IDENTIFIER
#version 330
uniform float B;
uniform B { vec4 a; };
out vec4 color;
void main() { color = a * B; }
