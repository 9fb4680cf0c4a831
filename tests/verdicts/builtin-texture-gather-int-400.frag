// textureGather on integer samplers returns the integer components of the four texels (GLSL 4.00 §8.9.3)
// mesa: accept
#version 400
uniform isampler2D labels;
uniform usampler2DArray layers;
in vec3 p;
out vec4 colour;
void main() {
    colour = vec4(textureGather(labels, p.xy, 1)) + vec4(textureGatherOffset(layers, p, ivec2(1, 0), 3));
}
