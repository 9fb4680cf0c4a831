// A sampler member of an output block is an error. GLSL 3.30 §4.3.7
// mesa: reject: 0:5(19): error: uniform/buffer in non-default interface block contains opaque variable
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
