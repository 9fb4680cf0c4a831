// textureGather with a component in 1.50 with GL_ARB_gpu_shader5. ARB_gpu_shader5
// mesa: accept
#version 150
#extension GL_ARB_gpu_shader5 : enable
uniform sampler2D s;
uniform sampler2DArrayShadow t;
in vec3 q;
out vec4 c;
void main() { c = textureGather(s, q.xy, 1) + textureGather(t, q, 0.5) + textureGatherOffset(s, q.xy, ivec2(-2, 3), 2); }
