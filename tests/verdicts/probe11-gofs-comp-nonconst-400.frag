// the component of textureGatherOffsets must be constant. GLSL 4.00 §8.9.3
// mesa: reject: 0:9(49): error: parameter `in comp' must be a constant expression
#version 400
uniform sampler2D s;
uniform int k;
const ivec2 o[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
in vec2 q;
out vec4 c;
void main() { c = textureGatherOffsets(s, q, o, k); }
