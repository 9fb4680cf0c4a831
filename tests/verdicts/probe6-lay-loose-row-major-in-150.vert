// `layout(row_major)` on a fragment input is an error. GLSL 1.50 §4.3.8
// mesa: reject: 0:4(1): error: invalid input layout qualifier used
#version 150
out mat2 m;
void main() { m = mat2(1.0); gl_Position = vec4(0.0); }
