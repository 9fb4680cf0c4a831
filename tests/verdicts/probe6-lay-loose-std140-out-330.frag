// `layout(std140)` on a fragment output is an error. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(1): error: uniform and shader storage block layout qualifiers std140, std430, packed, and shared can only be applied to uniform or shader storage blocks, not members
#version 330
layout(std140) out vec4 color;
void main() { color = vec4(1.0); }
