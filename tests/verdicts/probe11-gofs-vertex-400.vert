// textureGatherOffsets in a vertex shader. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
uniform sampler2DArray s;
const ivec2 o[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
in vec4 a;
out vec4 v;
void main() { v = textureGatherOffsets(s, a.xyz, o, 0); gl_Position = a; }
