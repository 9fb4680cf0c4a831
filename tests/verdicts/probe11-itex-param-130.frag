// filtered integer lookups inside functions taking integer samplers. GLSL 1.30 §6.1
// mesa: accept
#version 130
uniform isampler2D s;
uniform usampler2DArray t;
in vec3 q;
out vec4 c;
ivec4 a(isampler2D x) { return textureOffset(x, q.xy, ivec2(-3, 2)); }
uvec4 b(usampler2DArray x) { return textureGrad(x, q, vec2(0.1), vec2(0.2)); }
void main() { c = vec4(a(s)) + vec4(b(t)); }
