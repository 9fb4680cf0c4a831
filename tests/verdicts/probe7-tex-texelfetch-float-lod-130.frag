// texelFetch with a float lod: the lod is int and float does not convert to int. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no matching function for call to `texelFetch(sampler2D, ivec2, float)'; candidates are:
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = texelFetch(s, ivec2(0), 0.0);
}
