// textureOffset, textureLodOffset and textureGradOffset on sampler1DArray. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform sampler1DArray s;
in vec2 q;
out vec4 c;
void main() { c = textureOffset(s, q, 2) + textureLodOffset(s, q, 1.0, -3) + textureGradOffset(s, q, 1.0, 0.5, 7); }
