// GL_ARB_gpu_shader5 adds the int to uint conversion. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
out vec4 c;
void main() { uint u = 3; c = vec4(float(u)); }
