// An unsized array member of a uniform block is an error. GLSL 3.30 §4.1.9
// mesa: accept
#version 330
uniform B { vec4 a[]; };
out vec4 color;
void main() { color = a[0]; }
