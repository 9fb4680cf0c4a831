// int and uint mixed in arithmetic without GL_ARB_gpu_shader5. GLSL 3.30 §5.9
// mesa: reject: 0:7(24): error: could not implicitly convert operands to arithmetic operator
#version 330
uniform uint u;
uniform int i;
out vec4 c;
void main() { uint x = u + i; c = vec4(float(x)); }
