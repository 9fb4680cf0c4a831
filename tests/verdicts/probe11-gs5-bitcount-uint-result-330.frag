// bitCount of a uint returns an int, not a uint. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform uint u;
out vec4 c;
void main() { uint n = bitCount(u); c = vec4(float(n)); }
