// `.length()` on an array of uniform block instances. GLSL 3.30 §4.1.9, §5.9
// mesa: accept
#version 330
uniform B { vec4 a; } b[3];
out vec4 color;
void main() { color = b[0].a * float(b.length()); }
