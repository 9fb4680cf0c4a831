// a float variable for the out int exponent of frexp (the int converts to float on copy-out). ARB_gpu_shader5, GLSL 4.00 §6.1.1
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform float x;
out vec4 c;
void main() { float e; float m = frexp(x, e); c = vec4(m, e, 0.0, 1.0); }
