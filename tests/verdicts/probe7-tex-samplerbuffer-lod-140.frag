// texelFetch(samplerBuffer, int, int): buffer textures take no lod argument. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `texelFetch(samplerBuffer, int, int)'; candidates are:
#version 140
out vec4 c;
uniform samplerBuffer s;
void main() {
    c = texelFetch(s, 3, 0);
}
