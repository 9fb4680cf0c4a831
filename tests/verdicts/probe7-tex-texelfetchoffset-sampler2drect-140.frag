// texelFetchOffset(sampler2DRect, ivec2, ivec2). GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
out vec4 c;
uniform sampler2DRect s;
void main() {
    c = texelFetchOffset(s, ivec2(1), ivec2(1, 0));
}
