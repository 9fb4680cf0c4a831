#version 330 core
// WGSL filters no integer texture; glsl-run makes GL's nearest-texel lookup from gathers, which
// WGSL has for 2D textures only: `texture()` on an isampler3D is refused at the call
// (`texelFetch` is what runs).
// expect-error: 10:16 `texture` is not supported by glsl-run
uniform isampler3D labels;
in vec3 uvw;
out vec4 colour;
void main() {
    ivec4 id = texture(labels, uvw);
    colour = vec4(id) / 255.0;
}
