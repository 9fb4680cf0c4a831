// `layout(row_major)` on a uniform outside a block: matrix layout qualifiers apply to uniform blocks and their members. GLSL 1.40 §4.3.5.1
// mesa: reject: 0:4(1): error: uniform block layout qualifiers row_major and column_major may not be applied to variables outside of uniform blocks
#version 140
layout(row_major) uniform mat4 m;
out vec4 color;
void main() { color = m * vec4(1.0); }
