// GL_ARB_gpu_shader5 does not bring packSnorm2x16 (GLSL 4.20). ARB_gpu_shader5
// mesa: reject: 0:7(35): error: no function with name 'packSnorm2x16'
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform vec2 v;
out vec4 c;
void main() { c = unpackSnorm2x16(packSnorm2x16(v)).xyxy; }
