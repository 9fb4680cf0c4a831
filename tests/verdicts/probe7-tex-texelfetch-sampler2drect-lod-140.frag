// texelFetch(sampler2DRect, ivec2, int): rectangle textures take no lod. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `texelFetch(sampler2DRect, ivec2, int)'; candidates are:
#version 140
out vec4 c;
uniform sampler2DRect s;
void main() {
    c = texelFetch(s, ivec2(1), 0);
}
