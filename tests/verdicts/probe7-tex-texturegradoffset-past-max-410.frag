// textureGradOffset with offset 8, past gl_MaxProgramTexelOffset (7). GLSL 4.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 410
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureGradOffset(s, vec2(0.5), vec2(0.01), vec2(0.01), ivec2(0, 8));
}
