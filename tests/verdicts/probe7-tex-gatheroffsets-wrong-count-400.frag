// textureGatherOffsets with ivec2[3]: the offsets are exactly four. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: reject: 0:8(6): error: no matching function for call to `textureGatherOffsets(sampler2D, vec2, ivec2[3])'; candidates are:
#version 400
out vec4 c;
uniform sampler2D s;
const ivec2 offs[3] = ivec2[3](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1));
void main() {
    c = textureGatherOffsets(s, vec2(0.5), offs);
}
