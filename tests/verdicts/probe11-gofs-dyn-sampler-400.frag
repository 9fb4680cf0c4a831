// textureGatherOffsets on a sampler-array element chosen at run time. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
uniform sampler2D s[2];
uniform int k;
const ivec2 o[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
in vec2 q;
out vec4 c;
void main() { c = textureGatherOffsets(s[k], q, o); }
