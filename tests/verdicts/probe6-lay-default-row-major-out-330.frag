// `layout(row_major) out;` in a fragment shader is an error. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(1): error: invalid output layout qualifiers used
#version 330
layout(row_major) out;
out vec4 color;
void main() { color = vec4(1.0); }
