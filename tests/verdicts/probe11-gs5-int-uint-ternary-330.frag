// ?: with a uint and an int operand converts the int with GL_ARB_gpu_shader5. ARB_gpu_shader5, GLSL 4.00 §5.9
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform bool b;
uniform int i;
out vec4 c;
void main() { uint u = b ? 1u : i; c = vec4(float(u)); }
