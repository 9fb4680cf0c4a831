// GL_ARB_texture_gather brings textureGather and textureGatherOffset (without a component) to GLSL 1.30
// mesa: accept
#version 130
#extension GL_ARB_texture_gather : require
uniform sampler2D s;
in vec2 p;
out vec4 colour;
void main() {
    colour = textureGather(s, p) + textureGatherOffset(s, p, ivec2(1, -1));
}
