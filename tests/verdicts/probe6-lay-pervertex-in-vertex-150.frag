// `in gl_PerVertex` in a vertex shader is an error. GLSL 1.50 §7.1
// mesa: reject: 0:4(1): error: `in' interface block is not allowed for a vertex shader
#version 150

out vec4 color;
void main() { color = vec4(1.0); }
