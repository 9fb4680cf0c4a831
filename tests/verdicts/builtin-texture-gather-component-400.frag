// The component of textureGather must be a constant integral expression (GLSL 4.00 §8.9.3)
// mesa: reject: 0:9(31): error: parameter `in comp' must be a constant expression
#version 400
uniform sampler2D s;
uniform int k;
in vec2 p;
out vec4 colour;
void main() {
    colour = textureGather(s, p, k);
}
