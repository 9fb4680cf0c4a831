#version 400
// GLSL 4.00 lets a gather's offset vary; WGSL takes only constant offsets.
// expect-error: 9:45 the offset of `textureGatherOffset` must be a constant expression
uniform sampler2D image;
uniform ivec2 shift;
in vec2 uv;
out vec4 colour;
void main() {
    colour = textureGatherOffset(image, uv, shift);
}
