// `layout(row_major)` on a non-matrix member: allowed, it has no effect. GLSL 1.40 §4.3.5.1
// mesa: accept
#version 140
uniform B { layout(row_major) vec4 v; };
out vec4 color;
void main() { color = v; }
