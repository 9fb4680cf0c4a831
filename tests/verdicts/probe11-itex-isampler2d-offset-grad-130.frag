// textureOffset, textureLod and textureGrad on isampler2D. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform isampler2D s;
in vec2 q;
out vec4 c;
void main() { ivec4 a = textureOffset(s, q, ivec2(1, 0)) + textureLod(s, q, 2.0) + textureGrad(s, q, vec2(0.1), vec2(0.1)); c = vec4(a); }
