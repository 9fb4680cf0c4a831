// `layout(std140) in;` in a fragment shader: uniform block qualifiers go with `uniform` only. GLSL 1.50 §4.3.8
// mesa: reject: 0:4(1): error: invalid input layout qualifiers used
#version 150
layout(std140) in;
out vec4 color;
void main() { color = vec4(1.0); }
