// `layout(row_major)` on a uniform block holding a matrix. GLSL 1.40 §4.3.5.1
// mesa: accept
#version 140
layout(row_major) uniform B { mat4 m; };
out vec4 color;
void main() { color = m * vec4(1.0); }
