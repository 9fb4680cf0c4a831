// `layout(row_major)` on a loose uniform in 4.10. GLSL 4.10 §4.3.8.3
// mesa: reject: 0:4(1): error: uniform block layout qualifiers row_major and column_major may not be applied to variables outside of uniform blocks
#version 410
layout(row_major) uniform mat3 m;
out vec4 color;
void main() { color = vec4(m * vec3(1.0), 1.0); }
