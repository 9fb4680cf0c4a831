// textureProjLod, textureProjLodOffset, textureProjGrad and textureProjGradOffset on usampler2D. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform usampler2D s;
in vec4 q;
out vec4 c;
void main() { uvec4 a = textureProjLod(s, q, 1.0) + textureProjLodOffset(s, q.xyz, 0.0, ivec2(1)) + textureProjGrad(s, q, vec2(0.1), vec2(0.1)) + textureProjGradOffset(s, q.xyz, vec2(0.0), vec2(0.0), ivec2(-2)); c = vec4(a); }
