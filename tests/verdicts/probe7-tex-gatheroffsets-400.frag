// textureGatherOffsets(sampler2D, vec2, ivec2[4]) with a constant array of offsets. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s;
const ivec2 offs[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
void main() {
    c = textureGatherOffsets(s, vec2(0.5), offs);
}
