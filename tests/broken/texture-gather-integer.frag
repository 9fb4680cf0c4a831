#version 400
// A gather from an integer texture: glsl-run binds integer textures with no sampler to gather
// with, so it refuses the call (float and shadow samplers gather).
// expect-error: 9:19 `textureGather` is not supported by glsl-run
uniform isampler2D labels;
in vec2 uv;
out vec4 colour;
void main() {
    colour = vec4(textureGather(labels, uv));
}
