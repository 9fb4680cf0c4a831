// textureProj on sampler1DShadow takes a vec4 only. GLSL 1.30 §8.7
// mesa: reject: 0:7(24): error: no matching function for call to `textureProj(sampler1DShadow, vec3)'; candidates are:
#version 130
uniform sampler1DShadow s;
in vec4 q;
out vec4 c;
void main() { c = vec4(textureProj(s, q.xyz)); }
