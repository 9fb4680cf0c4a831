// texelFetch(usampler2D, ivec2, int) returns uvec4. GLSL 4.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 410
out vec4 c;
uniform usampler2D s;
void main() {
    uvec4 r = texelFetch(s, ivec2(1, 2), 0);
    c = vec4(r) / 255.0;
}
