// textureOffset with offset 8, past gl_MaxProgramTexelOffset (7): "A limited range of offset values are supported". GLSL 4.00 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureOffset(s, vec2(0.5), ivec2(8, 0));
}
