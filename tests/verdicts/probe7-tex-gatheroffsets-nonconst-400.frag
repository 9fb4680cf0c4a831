// textureGatherOffsets' offsets "must be constant" even in 4.00. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: reject: 0:8(41): error: parameter `in offsets' must be a constant expression
#version 400
out vec4 c;
uniform sampler2D s;
uniform ivec2 offs[4];
void main() {
    c = textureGatherOffsets(s, vec2(0.5), offs);
}
