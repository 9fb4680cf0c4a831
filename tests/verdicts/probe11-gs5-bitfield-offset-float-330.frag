// bitfieldExtract takes int offset and bits. ARB_gpu_shader5
// mesa: reject: 0:7(30): error: no matching function for call to `bitfieldExtract(int, float, int)'; candidates are:
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform int i;
out vec4 c;
void main() { c = vec4(float(bitfieldExtract(i, 1.0, 2))); }
