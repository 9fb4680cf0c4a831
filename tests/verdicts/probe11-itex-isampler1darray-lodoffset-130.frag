// texture, textureOffset and textureLodOffset on isampler1DArray. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform isampler1DArray s;
in vec2 q;
out vec4 c;
void main() { c = vec4(texture(s, q) + textureOffset(s, q, 1) + textureLodOffset(s, q, 0.0, -1) + textureGradOffset(s, q, 0.1, 0.1, 2)); }
