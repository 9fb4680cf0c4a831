// `layout(binding = N)` on a uniform block in 4.00 without 420pack is an error. GLSL 4.00 §4.3.8
// mesa: reject: 0:4(8): error: unrecognized layout identifier `binding'
#version 400
layout(binding = 0) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
