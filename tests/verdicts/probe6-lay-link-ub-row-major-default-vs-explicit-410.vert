// `layout(row_major) uniform;` in one stage and `layout(row_major)` on the block in the other: the same block. GLSL 4.10 §4.3.8.3
// mesa: accept
#version 410
layout(row_major) uniform;
uniform B { mat4 m; };
void main() { gl_Position = m[0]; }
