#version 330 core
// A lookup's offset must be a constant expression (GLSL 3.30 section 8.7).
// expect-error: 9:39 the offset of `textureOffset` must be a constant expression
uniform sampler2D image;
uniform int shift;
in vec2 uv;
out vec4 colour;
void main() {
    colour = textureOffset(image, uv, ivec2(shift, 0));
}
