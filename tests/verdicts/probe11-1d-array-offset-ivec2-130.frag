// the offset of textureOffset on sampler1DArray is an int. GLSL 1.30 §8.7
// mesa: reject: 0:7(19): error: no matching function for call to `textureOffset(sampler1DArray, vec2, ivec2)'; candidates are:
#version 130
uniform sampler1DArray s;
in vec2 q;
out vec4 c;
void main() { c = textureOffset(s, q, ivec2(1)); }
