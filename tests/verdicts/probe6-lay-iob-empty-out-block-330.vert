// An empty output block is an error. GLSL 3.30 §4.3.7
// mesa: reject: 0:4(9): error: syntax error, unexpected '}'
#version 330
out V { } vout;
void main() { gl_Position = vec4(0.0); }
