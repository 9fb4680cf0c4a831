// textureGatherOffset in 3.30 without an extension. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: reject: 0:7(6): error: no function with name 'textureGatherOffset'
#version 330
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureGatherOffset(s, vec2(0.5), ivec2(1));
}
