// frexp and ldexp on vectors. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform vec3 x;
out vec4 c;
void main() { ivec3 e; vec3 m = frexp(x, e); c = vec4(ldexp(m, e + 1), float(e.x)); }
