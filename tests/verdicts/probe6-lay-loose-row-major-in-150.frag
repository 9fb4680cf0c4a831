// `layout(row_major)` on a fragment input is an error. GLSL 1.50 §4.3.8
// mesa: reject: 0:4(1): error: invalid input layout qualifier used
#version 150
layout(row_major) in mat2 m;
out vec4 color;
void main() { color = vec4(m[0], m[1]); }
