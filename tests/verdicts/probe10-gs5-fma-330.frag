// GL_ARB_gpu_shader5 brings fma and ldexp to 3.30. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform float a;
out vec4 c;
void main() { int e; float m = frexp(a, e); c = vec4(fma(a, a, 1.0), ldexp(m, e), 0.0, 1.0); }
