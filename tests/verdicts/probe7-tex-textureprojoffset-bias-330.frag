// textureProjOffset(sampler2D, vec4, ivec2, float bias). GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureProjOffset(s, vec4(0.5, 0.5, 0.0, 1.0), ivec2(1), 0.5);
}
