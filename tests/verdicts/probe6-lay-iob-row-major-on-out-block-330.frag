// `layout(row_major)` on an output block. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(37): error: invalid qualifier for block 'V': row_major
#version 330
in V { mat4 m; } vin;
out vec4 color;
void main() { color = vin.m[0]; }
