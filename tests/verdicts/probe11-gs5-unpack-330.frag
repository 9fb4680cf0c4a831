// unpackUnorm4x8 and unpackSnorm4x8 with packSnorm4x8. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform vec4 v;
out vec4 c;
void main() { uint p = packSnorm4x8(v) ^ packUnorm4x8(v); c = unpackUnorm4x8(p) + unpackSnorm4x8(p); }
