// texelFetch and textureSize on isampler1D. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform isampler1D s;
out vec4 c;
void main() { c = vec4(texelFetch(s, textureSize(s, 0) - 1, 0)); }
