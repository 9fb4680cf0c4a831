// GL_ARB_gpu_shader5 integer functions in a vertex shader. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
in vec4 a;
flat out int v;
void main() { v = bitfieldExtract(int(a.x), 0, 8) + findLSB(uint(a.y)) + bitCount(floatBitsToInt(a.z)); gl_Position = a; }
