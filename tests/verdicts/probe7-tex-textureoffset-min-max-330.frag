// textureOffset at the limits of the offset range, -8 and 7 (gl_MinProgramTexelOffset / gl_MaxProgramTexelOffset). GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureOffset(s, vec2(0.5), ivec2(-8, 7));
}
