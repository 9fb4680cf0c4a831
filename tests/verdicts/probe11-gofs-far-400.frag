// textureGatherOffsets with an offset outside [-8, 7]. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
uniform sampler2D s;
const ivec2 o[4] = ivec2[4](ivec2(0), ivec2(9, 0), ivec2(0, -12), ivec2(1));
in vec2 q;
out vec4 c;
void main() { c = textureGatherOffsets(s, q, o); }
