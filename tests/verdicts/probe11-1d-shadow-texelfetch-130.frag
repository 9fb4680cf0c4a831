// texelFetch has no sampler1DShadow form. GLSL 1.30 §8.7
// mesa: reject: 0:6(24): error: no matching function for call to `texelFetch(sampler1DShadow, int, int)'; candidates are:
#version 130
uniform sampler1DShadow s;
out vec4 c;
void main() { c = vec4(texelFetch(s, 1, 0)); }
