// With GL_ARB_texture_gather alone the offset of textureGatherOffset must be constant. ARB_texture_gather
// mesa: reject: 0:8(51): error: parameter `in offset' must be a constant expression
#version 130
#extension GL_ARB_texture_gather : require
uniform sampler2D s;
uniform ivec2 o;
void main() {
    gl_FragColor = textureGatherOffset(s, vec2(0.5), o);
}
