// A layout qualifier on a struct member is an error. GLSL 3.30 §4.1.8
// mesa: reject: 0:4(12): error: only precision qualifiers may be applied to structure members
#version 330
struct S { layout(row_major) mat4 m; };
uniform S s;
out vec4 color;
void main() { color = s.m[0]; }
