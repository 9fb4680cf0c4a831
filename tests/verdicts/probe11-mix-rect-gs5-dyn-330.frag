// an array of sampler2DRect indexed at run time and gathered with GL_ARB_gpu_shader5. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform sampler2DRect s[2];
uniform int k;
in vec2 q;
out vec4 c;
void main() { c = texture(s[k], q) + textureGather(s[k], q, 3); }
