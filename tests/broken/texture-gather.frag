#version 400
// GLSL 4.00's textureGather: naga's GLSL front end has none, so glsl-run refuses it at the call.
// expect-error: 8:14 `textureGather` is not supported by glsl-run
uniform sampler2D image;
in vec2 uv;
out vec4 colour;
void main() {
    colour = textureGather(image, uv);
}
