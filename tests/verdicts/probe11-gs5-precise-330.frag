// the precise qualifier of GL_ARB_gpu_shader5. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform vec4 a;
out vec4 c;
void main() { precise vec4 x = a * a + a; c = fma(x, a, x); }
