// A uniform block with an instance name: members are reached as `b.a`. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
uniform B { vec4 a; float f; } b;
out vec4 color;
void main() { color = b.a * b.f; }
