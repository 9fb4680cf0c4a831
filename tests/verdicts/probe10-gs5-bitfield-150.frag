// GL_ARB_gpu_shader5 brings bitfieldExtract to 1.50. ARB_gpu_shader5
// mesa: accept
#version 150
#extension GL_ARB_gpu_shader5 : require
uniform int v;
out vec4 c;
void main() { c = vec4(float(bitfieldExtract(v, 1, 3)), float(findMSB(v)), float(bitCount(v)), 1.0); }
