// `layout(std140)` on a block member: packing qualifiers go on blocks only. GLSL 1.40 §4.3.5.1
// mesa: reject: 0:4(33): error: uniform/shader storage block layout qualifiers std140, std430, packed, and shared can only be applied to uniform/shader storage blocks, not members
#version 140
uniform B { layout(std140) vec4 v; };
out vec4 color;
void main() { color = v; }
