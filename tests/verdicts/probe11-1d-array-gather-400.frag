// textureGather has no sampler1DArray form. GLSL 4.00 §8.9.3
// mesa: reject: 0:6(19): error: no matching function for call to `textureGather(sampler1DArray, vec2)'; candidates are:
#version 400
uniform sampler1DArray s;
out vec4 c;
void main() { c = textureGather(s, vec2(0.5)); }
