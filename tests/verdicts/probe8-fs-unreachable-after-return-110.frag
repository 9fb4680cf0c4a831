// Statements after a return in the same block: unreachable but valid (GLSL §6.4 "Jumps")
// mesa: accept
#version 110
uniform float u;
float f(float x) { return x; x = 1.0; }
void main() { gl_FragColor = vec4(f(u)); }
