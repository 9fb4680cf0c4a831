// `layout(std140 = 1)`: std140 takes no value. GLSL 3.30 §4.3.8.3
// mesa: reject: 0:4(8): error: unrecognized layout identifier `std140'
#version 330
layout(std140 = 1) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
