// textureGatherOffsets with a local non-const array of offsets. GLSL 4.00 §8.9.3
// mesa: reject: 0:7(119): error: parameter `in offsets' must be a constant expression
#version 400
uniform sampler2D s;
in vec2 q;
out vec4 c;
void main() { ivec2 o[4] = ivec2[](ivec2(-1), ivec2(2, -3), ivec2(4, 0), ivec2(0, 5)); c = textureGatherOffsets(s, q, o); }
