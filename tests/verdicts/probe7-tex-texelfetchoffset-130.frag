// texelFetchOffset(sampler2D, ivec2, int, ivec2). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = texelFetchOffset(s, ivec2(1), 0, ivec2(1, -1));
}
