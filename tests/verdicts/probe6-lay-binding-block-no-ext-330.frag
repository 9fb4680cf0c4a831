// `layout(binding = N)` on a uniform block in 3.30 without 420pack is an error. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(16): error: unrecognized layout identifier `binding'
#version 330
layout(std140, binding = 1) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
