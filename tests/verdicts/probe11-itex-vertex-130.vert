// filtered lookups on isampler2D and usampler2DArray in a vertex shader. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform isampler2D s;
uniform usampler2DArray t;
in vec4 a;
flat out ivec4 v;
void main() { v = texture(s, a.xy) + ivec4(textureLod(t, a.xyz, 1.0)) + textureGradOffset(s, a.xy, vec2(0.0), vec2(0.0), ivec2(1)); gl_Position = a; }
