// textureOffset with offset -9, below gl_MinProgramTexelOffset (-8). GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureOffset(s, vec2(0.5), ivec2(-9, 0));
}
