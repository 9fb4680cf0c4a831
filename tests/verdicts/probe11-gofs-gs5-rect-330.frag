// textureGatherOffsets on sampler2DRect in 3.30 with GL_ARB_gpu_shader5. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform sampler2DRect s;
const ivec2 o[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
in vec2 q;
out vec4 c;
void main() { c = textureGatherOffsets(s, q, o, 2); }
