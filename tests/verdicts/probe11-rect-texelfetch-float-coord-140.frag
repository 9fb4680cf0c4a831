// texelFetch on sampler2DRect takes integer coordinates. GLSL 1.40 §8.7
// mesa: reject: 0:6(19): error: no matching function for call to `texelFetch(sampler2DRect, vec2)'; candidates are:
#version 140
uniform sampler2DRect s;
out vec4 c;
void main() { c = texelFetch(s, vec2(1.0)); }
