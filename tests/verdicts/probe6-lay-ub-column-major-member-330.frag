// `layout(column_major)` on a member inside a `row_major` block. GLSL 3.30 §4.3.8.3
// mesa: accept
#version 330
layout(row_major) uniform B { layout(column_major) mat4 m; mat4 n; };
out vec4 color;
void main() { color = m * n * vec4(1.0); }
