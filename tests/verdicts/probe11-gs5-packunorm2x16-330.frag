// GL_ARB_gpu_shader5 does not bring packUnorm2x16. ARB_gpu_shader5, GLSL 4.00 §8.4
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform vec2 v;
out vec4 c;
void main() { c = unpackUnorm2x16(packUnorm2x16(v)).xyxy; }
