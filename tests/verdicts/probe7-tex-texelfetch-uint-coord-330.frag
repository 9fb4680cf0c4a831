// texelFetch with a uvec2 coordinate: uvec2 does not convert to ivec2. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `texelFetch(sampler2D, uvec2, int)'; candidates are:
#version 330
out vec4 c;
uniform sampler2D s;
void main() {
    c = texelFetch(s, uvec2(1u), 0);
}
