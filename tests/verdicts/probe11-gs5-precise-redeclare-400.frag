// precise applied to an already declared output. GLSL 4.00 §4.9
// mesa: accept
#version 400
uniform vec4 a;
out vec4 c;
precise c;
void main() { c = a * a + a; }
