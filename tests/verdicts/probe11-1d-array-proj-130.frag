// textureProj has no sampler1DArray form. GLSL 1.30 §8.7
// mesa: reject: 0:7(19): error: no matching function for call to `textureProj(sampler1DArray, vec3)'; candidates are:
#version 130
uniform sampler1DArray s;
in vec3 q;
out vec4 c;
void main() { c = textureProj(s, q); }
