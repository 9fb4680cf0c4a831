// an array of samplers indexed by a uint with GL_ARB_gpu_shader5. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform usampler2D s[2];
uniform uint u;
in vec2 q;
out vec4 c;
void main() { c = vec4(texelFetch(s[u], ivec2(q), 0)); }
