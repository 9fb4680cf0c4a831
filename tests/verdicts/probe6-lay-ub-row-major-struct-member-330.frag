// `layout(row_major)` on a struct-typed block member applies to the struct's matrices. GLSL 3.30 §4.3.8.3
// mesa: accept
#version 330
struct S { mat4 m; vec4 v; };
uniform B { layout(row_major) S s; };
out vec4 color;
void main() { color = s.m * s.v; }
