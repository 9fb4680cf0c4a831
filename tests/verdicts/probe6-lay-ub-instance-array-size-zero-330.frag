// An array of block instances of size 0 is an error. GLSL 3.30 §4.1.9
// mesa: reject: 0:4(25): error: array size must be > 0
#version 330
uniform B { vec4 a; } b[0];
out vec4 color;
void main() { color = vec4(1.0); }
