// an int variable for the out uint carry of uaddCarry (no uint to int conversion). ARB_gpu_shader5, GLSL 4.00 §6.1.1
// mesa: reject: 0:7(35): error: no matching function for call to `uaddCarry(uint, uint, int)'; candidates are:
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform uint a;
out vec4 c;
void main() { int carry; uint s = uaddCarry(a, a, carry); c = vec4(float(s), float(carry), 0.0, 1.0); }
