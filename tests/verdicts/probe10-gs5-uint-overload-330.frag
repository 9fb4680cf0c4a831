// GL_ARB_gpu_shader5: a uint parameter takes an int argument. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
out vec4 c;
float f(uint u) { return float(u); }
void main() { c = vec4(f(2)); }
