// A member of a block with an instance name does not clash with a global of the same name. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
uniform vec4 x;
uniform B { vec4 x; } b;
out vec4 color;
void main() { color = x + b.x; }
