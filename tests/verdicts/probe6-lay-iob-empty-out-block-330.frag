// An empty output block is an error. GLSL 3.30 §4.3.7
// mesa: reject: 0:4(9): error: syntax error, unexpected '}'
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
