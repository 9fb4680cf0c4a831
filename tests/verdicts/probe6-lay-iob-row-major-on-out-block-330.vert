// `layout(row_major)` on an output block. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(37): error: invalid qualifier for block 'V': row_major
#version 330
layout(row_major) out V { mat4 m; } vout;
void main() { vout.m = mat4(1.0); gl_Position = vec4(0.0); }
