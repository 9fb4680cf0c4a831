// GL_ARB_gpu_shader5: textureGather with a component on an element of a sampler array chosen at run time. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform sampler2D s[3];
uniform int i;
out vec4 c;
void main() { c = textureGather(s[i], vec2(0.5), 3); }
