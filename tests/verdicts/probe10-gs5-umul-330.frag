// GL_ARB_gpu_shader5 brings umulExtended to 3.30. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform uint a;
out vec4 c;
void main() { uint hi; uint lo; umulExtended(a, a, hi, lo); uint carry; uint s = uaddCarry(a, a, carry); c = vec4(float(hi), float(lo), float(s), float(carry)); }
