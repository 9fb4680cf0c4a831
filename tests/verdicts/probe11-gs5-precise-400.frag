// the precise qualifier in 4.00. GLSL 4.00 §4.9
// mesa: accept
#version 400
uniform vec4 a;
out vec4 c;
void main() { precise vec4 x = a * a + a; c = x; }
