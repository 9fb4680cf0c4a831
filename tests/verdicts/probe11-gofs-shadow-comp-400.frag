// textureGatherOffsets on a shadow sampler takes no component. GLSL 4.00 §8.9.3
// mesa: reject: 0:8(19): error: no matching function for call to `textureGatherOffsets(sampler2DShadow, vec2, float, ivec2[4], int)'; candidates are:
#version 400
uniform sampler2DShadow s;
const ivec2 o[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
in vec2 q;
out vec4 c;
void main() { c = textureGatherOffsets(s, q, 0.5, o, 1); }
