// GL_ARB_gpu_shader5 does not bring packHalf2x16. ARB_gpu_shader5, GLSL 4.20 §8.4
// mesa: reject: 0:7(30): error: no function with name 'packHalf2x16'
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform vec2 v;
out vec4 c;
void main() { c = vec4(float(packHalf2x16(v))); }
