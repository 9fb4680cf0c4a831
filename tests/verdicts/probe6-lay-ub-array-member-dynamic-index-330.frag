// An array member of a uniform block indexed with a uniform. GLSL 3.30 §4.1.9
// mesa: accept
#version 330
uniform int i;
uniform B { vec4 a[4]; };
out vec4 color;
void main() { color = a[i]; }
