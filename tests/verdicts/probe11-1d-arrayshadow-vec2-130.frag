// texture on sampler1DArrayShadow takes a vec3. GLSL 1.30 §8.7
// mesa: reject: 0:7(24): error: no matching function for call to `texture(sampler1DArrayShadow, vec2)'; candidates are:
#version 130
uniform sampler1DArrayShadow s;
in vec3 q;
out vec4 c;
void main() { c = vec4(texture(s, q.xy)); }
