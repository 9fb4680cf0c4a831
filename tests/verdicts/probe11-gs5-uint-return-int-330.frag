// returning an int from a uint function with GL_ARB_gpu_shader5. ARB_gpu_shader5, GLSL 4.00 §6.1
// mesa: reject: 0:7(12): error: `return' with wrong type int, in function `g' returning uint
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform int i;
out vec4 c;
uint g() { return i; }
void main() { c = vec4(float(g())); }
