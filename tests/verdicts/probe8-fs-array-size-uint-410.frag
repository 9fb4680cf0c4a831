// An array sized by a uint literal `3u` (GLSL §4.1.9: an integral constant expression)
// mesa: accept
#version 410
out vec4 c;
uniform float u[3u];
void main() { c = vec4(u[2]); }
