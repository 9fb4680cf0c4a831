// Layout qualifier names are case-insensitive in desktop GLSL before 4.x? `layout(STD140)`. GLSL 3.30 §4.3.8
// mesa: accept
#version 330
layout(STD140) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
