// One anonymous block and one named block with the same member name: no clash. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
uniform A { vec4 x; };
uniform B { vec4 x; } b;
out vec4 color;
void main() { color = x + b.x; }
