// textureOffset on isampler1D (a filtered integer 1D lookup). GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform isampler1D s;
out vec4 c;
void main() { c = vec4(textureOffset(s, 0.5, 1)); }
