// textureGatherOffsets(sampler2DShadow, vec2, float refZ, ivec2[4]). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2DShadow s;
const ivec2 offs[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
void main() {
    c = textureGatherOffsets(s, vec2(0.5), 0.5, offs);
}
