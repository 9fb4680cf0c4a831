// texelFetch has no sampler2DRectShadow form. GLSL 1.40 §8.7
// mesa: reject: 0:6(19): error: no matching function for call to `texelFetch(sampler2DRectShadow, ivec2)'; candidates are:
#version 140
uniform sampler2DRectShadow s;
out vec4 c;
void main() { c = texelFetch(s, ivec2(1)); }
