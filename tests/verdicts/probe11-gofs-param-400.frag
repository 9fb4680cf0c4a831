// textureGatherOffsets inside a function taking the sampler. GLSL 4.00 §6.1
// mesa: accept
#version 400
uniform sampler2DShadow s;
const ivec2 o[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
in vec2 q;
out vec4 c;
vec4 g(sampler2DShadow t, float r) { return textureGatherOffsets(t, q, r, o); }
void main() { c = g(s, 0.5); }
