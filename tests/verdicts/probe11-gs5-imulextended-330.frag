// imulExtended and umulExtended on vectors. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform ivec2 a;
uniform uvec4 u;
out vec4 c;
void main() { ivec2 hi, lo; imulExtended(a, a * 3, hi, lo); uvec4 h, l; umulExtended(u, u, h, l); c = vec4(hi, lo) + vec4(h ^ l); }
