// `layout(row_major, column_major)` on a block: the last matrix layout wins. GLSL 3.30 §4.3.8.3
// mesa: accept
#version 330
layout(row_major, column_major) uniform B { mat4 m; };
out vec4 color;
void main() { color = m * vec4(1.0); }
