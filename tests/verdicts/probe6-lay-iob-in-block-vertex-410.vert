// An input block in a 4.10 vertex shader is an error. GLSL 4.10 §4.3.7
// mesa: reject: 0:4(1): error: `in' interface block is not allowed for a vertex shader
#version 410
in I { vec4 p; } i;
void main() { gl_Position = i.p; }
