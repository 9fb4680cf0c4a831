// textureProjGradOffset(sampler2D, vec4, vec2, vec2, ivec2). GLSL 4.00 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureProjGradOffset(s, vec4(0.5, 0.5, 0.0, 1.0), vec2(0.01), vec2(0.01), ivec2(1));
}
