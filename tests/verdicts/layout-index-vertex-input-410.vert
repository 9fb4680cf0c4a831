// `layout(index = N)` on a vertex shader input: index is for fragment outputs (GLSL 4.10 section 4.3.8.2).
// mesa: reject: 0:4(1): error: invalid input layout qualifier used
#version 410
layout(location = 0, index = 1) in vec4 p;
void main() { gl_Position = p; }
