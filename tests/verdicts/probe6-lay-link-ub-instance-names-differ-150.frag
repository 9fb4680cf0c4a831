// A uniform block with instance `a` in one stage and `b` in the other: instance names need not match. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
uniform B { vec4 x; } b;
out vec4 color;
void main() { color = b.x; }
