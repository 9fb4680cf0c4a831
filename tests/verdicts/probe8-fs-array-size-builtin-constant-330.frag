// An array sized by the built-in constant `gl_MaxDrawBuffers` (GLSL §7.4 "Built-in Constants")
// mesa: accept
#version 330
out vec4 c;
uniform float u[gl_MaxDrawBuffers];
void main() { c = vec4(u[0]); }
