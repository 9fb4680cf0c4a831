// bitCount after GL_ARB_gpu_shader5 is disabled. GLSL 3.30 §3.3
// mesa: reject: 0:8(30): error: no function with name 'bitCount'
#version 330
#extension GL_ARB_gpu_shader5 : enable
#extension GL_ARB_gpu_shader5 : disable
uniform int i;
out vec4 c;
void main() { c = vec4(float(bitCount(i))); }
