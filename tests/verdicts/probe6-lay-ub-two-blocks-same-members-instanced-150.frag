// Two blocks may have members with the same names when both have instance names. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
uniform A { vec4 x; } a;
uniform B { vec4 x; } b;
out vec4 color;
void main() { color = a.x + b.x; }
