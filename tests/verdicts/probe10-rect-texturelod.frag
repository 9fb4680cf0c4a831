// textureLod has no rectangle form (one level). GLSL 1.40 §8.7
// mesa: reject: 0:6(19): error: no matching function for call to `textureLod(sampler2DRect, vec2, float)'; candidates are:
#version 140
uniform sampler2DRect s;
out vec4 c;
void main() { c = textureLod(s, vec2(1.0), 0.0); }
