// texelFetch(sampler2D, ivec2, int lod). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = texelFetch(s, ivec2(1, 2), 0);
}
