// texelFetchOffset on isampler1DArray in a loop. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform isampler1DArray s;
out vec4 c;
void main() {
    ivec4 a = ivec4(0);
    for (int l = 0; l < textureSize(s, 0).y; l++) a += texelFetchOffset(s, ivec2(2, l), 0, -1);
    c = vec4(a);
}
