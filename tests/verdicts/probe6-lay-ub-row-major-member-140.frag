// `layout(row_major)` on a matrix member of a uniform block. GLSL 1.40 §4.3.5.1
// mesa: accept
#version 140
uniform B { layout(row_major) mat4 m; };
out vec4 color;
void main() { color = m * vec4(1.0); }
