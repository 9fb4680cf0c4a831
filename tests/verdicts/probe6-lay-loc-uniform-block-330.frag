// `layout(location = N)` on a uniform block is an error. GLSL 3.30 §4.3.8.3
// mesa: reject: 0:0(0): error: invalid qualifier for block 'B':  location
#version 330
layout(location = 0) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
