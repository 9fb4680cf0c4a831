// `layout(points) in;` in a fragment shader is an error: a geometry shader qualifier. GLSL 1.50 §4.3.8.1
// mesa: reject: 0:4(1): error: invalid input layout qualifiers used
#version 150
layout(points) in;
out vec4 color;
void main() { color = vec4(1.0); }
