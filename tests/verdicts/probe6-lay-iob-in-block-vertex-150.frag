// An input block in a vertex shader is an error (vertex inputs cannot be blocks). GLSL 1.50 §4.3.7
// mesa: reject: 0:4(1): error: `in' interface block is not allowed for a vertex shader
#version 150

out vec4 color;
void main() { color = vec4(1.0); }
