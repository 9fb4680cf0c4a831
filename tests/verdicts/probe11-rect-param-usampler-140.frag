// a usampler2DRect and a sampler2DRectShadow passed to functions. GLSL 1.40 §6.1
// mesa: accept
#version 140
uniform usampler2DRect u;
uniform sampler2DRectShadow z;
out vec4 c;
uint first(usampler2DRect t, ivec2 p) { return texelFetchOffset(t, p, ivec2(1, 0)).x; }
float depth(sampler2DRectShadow t, vec4 p) { return textureProj(t, p) + textureOffset(t, p.xyz, ivec2(-2)); }
void main() { c = vec4(float(first(u, ivec2(2))), depth(z, vec4(1.0)), 0.0, 1.0); }
