// texelFetch(sampler2D, ivec2) without its lod argument. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `texelFetch(sampler2D, ivec2)'; candidates are:
#version 330
out vec4 c;
uniform sampler2D s;
void main() {
    c = texelFetch(s, ivec2(0));
}
