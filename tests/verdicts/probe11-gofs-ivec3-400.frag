// the offsets of textureGatherOffsets are ivec2, not ivec3. GLSL 4.00 §8.9.3
// mesa: reject: 0:8(19): error: no matching function for call to `textureGatherOffsets(sampler2D, vec2, ivec3[4])'; candidates are:
#version 400
uniform sampler2D s;
const ivec3 o[4] = ivec3[4](ivec3(0), ivec3(1), ivec3(2), ivec3(3));
in vec2 q;
out vec4 c;
void main() { c = textureGatherOffsets(s, q, o); }
