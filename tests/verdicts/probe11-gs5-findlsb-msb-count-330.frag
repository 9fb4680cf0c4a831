// findLSB, findMSB and bitCount return int types for uint arguments. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform uvec3 u;
uniform int i;
out vec4 c;
void main() { ivec3 l = findLSB(u); ivec3 m = findMSB(u); ivec3 n = bitCount(u); int k = findMSB(i) + bitCount(i); c = vec4(l + m + n, k); }
