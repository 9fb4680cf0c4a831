// textureGatherOffsets with offsets at the bounds -8 and 7. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
uniform sampler2D s;
const ivec2 o[4] = ivec2[4](ivec2(-8, -8), ivec2(7, -8), ivec2(-8, 7), ivec2(7, 7));
in vec2 q;
out vec4 c;
void main() { c = textureGatherOffsets(s, q, o); }
