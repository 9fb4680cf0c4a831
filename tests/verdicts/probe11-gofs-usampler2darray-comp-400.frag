// textureGatherOffsets with a component on usampler2DArray. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
uniform usampler2DArray s;
const ivec2 o[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
in vec3 q;
out vec4 c;
void main() { uvec4 g = textureGatherOffsets(s, q, o, 2); c = vec4(g); }
