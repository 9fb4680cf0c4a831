// GL_ARB_gpu_shader5 brings packUnorm4x8 to 3.30. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform vec4 v;
out vec4 c;
void main() { c = unpackUnorm4x8(packUnorm4x8(v)); }
