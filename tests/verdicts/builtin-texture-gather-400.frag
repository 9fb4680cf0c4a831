// textureGather and textureGatherOffset on 2D, array, cube and shadow samplers (GLSL 4.00 §8.9.3)
// mesa: accept
#version 400
uniform sampler2D s;
uniform sampler2DArray a;
uniform samplerCube c;
uniform sampler2DShadow d;
uniform samplerCubeShadow e;
in vec4 p;
out vec4 colour;
void main() {
    colour = textureGather(s, p.xy) + textureGather(s, p.xy, 3) + textureGatherOffset(s, p.xy, ivec2(-1, 1), 2)
        + textureGather(a, p.xyz, 1) + textureGather(c, p.xyz) + textureGather(d, p.xy, p.z)
        + textureGatherOffset(d, p.xy, p.z, ivec2(1, 0)) + textureGather(e, p.xyz, p.w);
}
