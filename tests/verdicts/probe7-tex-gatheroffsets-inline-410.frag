// textureGatherOffsets with an array constructor of constant offsets as the argument. GLSL 4.10 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 410
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureGatherOffsets(s, vec2(0.5), ivec2[4](ivec2(0), ivec2(1, 0), ivec2(0, 1), ivec2(1)));
}
