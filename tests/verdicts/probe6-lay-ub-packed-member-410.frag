// `layout(packed)` on a block member is an error. GLSL 4.10 §4.3.8.3
// mesa: reject: 0:4(33): error: uniform/shader storage block layout qualifiers std140, std430, packed, and shared can only be applied to uniform/shader storage blocks, not members
#version 410
uniform B { layout(packed) mat4 m; };
out vec4 color;
void main() { color = m[0]; }
