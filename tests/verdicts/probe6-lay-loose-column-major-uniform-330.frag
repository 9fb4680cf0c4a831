// `layout(column_major)` on a loose uniform. GLSL 3.30 §4.3.8.3
// mesa: reject: 0:4(1): error: uniform block layout qualifiers row_major and column_major may not be applied to variables outside of uniform blocks
#version 330
layout(column_major) uniform mat4 m;
out vec4 color;
void main() { color = m * vec4(1.0); }
