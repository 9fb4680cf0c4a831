// the level of textureLod on sampler1DArrayShadow is a float; an int converts. GLSL 1.30 §4.1.10
// mesa: accept
#version 130
uniform sampler1DArrayShadow s;
uniform int lod;
out vec4 c;
void main() { c = vec4(textureLod(s, vec3(0.5), lod)); }
