// From 4.00 an array of uniform blocks may be indexed with a dynamically uniform expression. GLSL 4.00 §4.3.7
// mesa: accept
#version 400
uniform int i;
uniform B { vec4 a; } b[2];
out vec4 color;
void main() { color = b[i].a; }
