// `#extension all : enable` (all may only be warn or disable). GLSL 3.30 §3.3
// mesa: reject: 0:4(12): error: cannot enable all extensions
#version 330
#extension all : enable
uniform int i;
out vec4 c;
void main() { c = vec4(float(bitCount(i))); }
