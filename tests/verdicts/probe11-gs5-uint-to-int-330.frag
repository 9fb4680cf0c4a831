// there is no uint to int implicit conversion even with GL_ARB_gpu_shader5. ARB_gpu_shader5, GLSL 4.00 §4.1.10
// mesa: reject: 0:7(15): error: initializer of type uint cannot be assigned to variable of type int
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform uint u;
out vec4 c;
void main() { int k = u; c = vec4(float(k)); }
