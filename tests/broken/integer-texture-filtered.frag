#version 330 core
// An integer texture cannot be filtered in WGSL: `texture()` on an isampler2D is refused at the
// call (OpenGL reads it with nearest filtering); `texelFetch` is what runs.
// expect-error: 9:16 `texture` is not supported by glsl-run
uniform isampler2D labels;
in vec2 uv;
out vec4 colour;
void main() {
    ivec4 id = texture(labels, uv);
    colour = vec4(id) / 255.0;
}
