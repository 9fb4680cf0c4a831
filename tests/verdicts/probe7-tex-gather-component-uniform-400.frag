// The component of textureGather must be a constant integral expression. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: reject: 0:8(34): error: parameter `in comp' must be a constant expression
#version 400
out vec4 c;
uniform sampler2D s;
uniform int k;
void main() {
    c = textureGather(s, vec2(0.5), k);
}
