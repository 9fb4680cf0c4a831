// bitfieldExtract in 3.30 without GL_ARB_gpu_shader5. GLSL 4.00 §8.8
// mesa: reject: 0:6(30): error: no function with name 'bitfieldExtract'
#version 330
uniform int v;
out vec4 c;
void main() { c = vec4(float(bitfieldExtract(v, 1, 3))); }
