// textureGatherOffsets with a local const array of offsets. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
uniform sampler2D s;
in vec2 q;
out vec4 c;
void main() { const ivec2 o[4] = ivec2[](ivec2(-1), ivec2(2, -3), ivec2(4, 0), ivec2(0, 5)); c = textureGatherOffsets(s, q, o, 1); }
