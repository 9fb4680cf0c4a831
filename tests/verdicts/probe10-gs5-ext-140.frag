// GL_ARB_gpu_shader5 in GLSL 1.40 (it requires 1.50). ARB_gpu_shader5
// mesa: accept
#version 140
#extension GL_ARB_gpu_shader5 : enable
uniform int v;
out vec4 c;
void main() { c = vec4(float(bitfieldReverse(v))); }
