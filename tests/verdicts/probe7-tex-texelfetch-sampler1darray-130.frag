// texelFetch(sampler1DArray, ivec2, int lod). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler1DArray s;
void main() {
    gl_FragColor = texelFetch(s, ivec2(1, 0), 0);
}
