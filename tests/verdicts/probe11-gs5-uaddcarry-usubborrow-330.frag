// uaddCarry and usubBorrow with out arguments. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform uvec2 a;
uniform uvec2 b;
out vec4 c;
void main() { uvec2 carry; uvec2 s = uaddCarry(a, b, carry); uint borrow; uint d = usubBorrow(a.x, b.x, borrow); c = vec4(s + carry, d, borrow); }
