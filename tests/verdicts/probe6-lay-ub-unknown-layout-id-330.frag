// An unknown layout identifier on a uniform block is an error. GLSL 3.30 §4.3.8 "Layout Qualifiers"
// mesa: reject: 0:4(8): error: unrecognized layout identifier `std141'
#version 330
layout(std141) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
