// textureGatherOffset(sampler2D, vec2, ivec2, int comp). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureGatherOffset(s, vec2(0.5), ivec2(1), 3);
}
