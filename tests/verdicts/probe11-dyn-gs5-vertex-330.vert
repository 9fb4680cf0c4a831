// an array of samplers indexed at run time in a vertex shader with GL_ARB_gpu_shader5. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform sampler2D s[2];
uniform int k;
in vec4 a;
out vec4 v;
void main() { v = textureLod(s[k], a.xy, 0.0); gl_Position = a; }
