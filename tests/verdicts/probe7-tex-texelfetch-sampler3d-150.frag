// texelFetch(sampler3D, ivec3, int lod). GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform sampler3D s;
void main() {
    c = texelFetch(s, ivec3(1), 0);
}
