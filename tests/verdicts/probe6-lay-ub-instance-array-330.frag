// An array of uniform block instances indexed with constants. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
uniform B { vec4 a; } b[3];
out vec4 color;
void main() { color = b[0].a + b[2].a; }
