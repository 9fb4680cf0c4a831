// an ivec2 initializes a uvec2, and max takes (uvec2, ivec2) with GL_ARB_gpu_shader5. ARB_gpu_shader5, GLSL 4.00 §6.1
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform ivec2 i;
out vec4 c;
void main() { uvec2 v = i; uvec2 w = max(v, i); c = vec4(vec2(v), vec2(w)); }
