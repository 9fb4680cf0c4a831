// int arguments to a uint array constructor with GL_ARB_gpu_shader5. ARB_gpu_shader5, GLSL 4.00 §5.4.4
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform int i;
out vec4 c;
void main() { uint a[2] = uint[2](1, i); c = vec4(float(a[0] + a[1])); }
