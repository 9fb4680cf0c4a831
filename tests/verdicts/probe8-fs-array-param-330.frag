// A function with a sized array parameter: arrays are allowed as arguments (GLSL 1.10 §6.1.1 "Function Calling Conventions")
// mesa: accept
#version 330
out vec4 c;
uniform float u[3];
float sum(float a[3]) { return a[0] + a[1] + a[2]; }
void main() { c = vec4(sum(u)); }
