// int and uint mixed in arithmetic, comparison and compound assignment with GL_ARB_gpu_shader5. ARB_gpu_shader5, GLSL 4.00 §4.1.10
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform uint u;
uniform int i;
out vec4 c;
void main() { uint x = u + i; bool lt = u < i; x *= i; uvec2 v = uvec2(3u) - ivec2(i); c = vec4(float(x), float(lt), vec2(v)); }
