// `layout(shared)` on a block member is an error. GLSL 3.30 §4.3.8.3
// mesa: reject: 0:4(33): error: uniform/shader storage block layout qualifiers std140, std430, packed, and shared can only be applied to uniform/shader storage blocks, not members
#version 330
uniform B { layout(shared) vec4 v; };
out vec4 color;
void main() { color = v; }
