// `layout(std140, row_major)` combines a packing and a matrix layout on a block. GLSL 3.30 §4.3.8.3
// mesa: accept
#version 330
layout(std140, row_major) uniform B { mat4 m; vec4 v; };
out vec4 color;
void main() { color = m * v; }
