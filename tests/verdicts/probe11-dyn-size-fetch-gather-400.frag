// textureSize, texelFetch and textureGather on a sampler-array element chosen at run time. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform sampler2D s[2];
uniform int k;
out vec4 c;
void main() { ivec2 z = textureSize(s[k], 0); c = texelFetch(s[k], z / 2, 0) + textureGather(s[1 - k], vec2(0.5), 2) + textureGatherOffset(s[k], vec2(0.5), ivec2(1)); }
