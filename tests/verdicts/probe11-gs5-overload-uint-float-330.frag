// an int argument to overloads taking uint and float. ARB_gpu_shader5, GLSL 4.00 §6.1
// mesa: reject: 0:9(24): error: no matching function for call to `f(int)'; candidates are:
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform int i;
out vec4 c;
float f(uint x) { return 1.0; }
float f(float x) { return 2.0; }
void main() { c = vec4(f(i)); }
