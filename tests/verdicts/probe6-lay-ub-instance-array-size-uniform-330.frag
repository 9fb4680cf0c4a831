// A non-constant array size for block instances is an error. GLSL 3.30 §4.1.9
// mesa: reject: 0:5(25): error: array size must be a constant valued expression
#version 330
uniform int n;
uniform B { vec4 a; } b[n];
out vec4 color;
void main() { color = b[0].a; }
