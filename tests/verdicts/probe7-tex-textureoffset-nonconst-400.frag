// textureOffset with a uniform offset is still an error in 4.00 (only gather offsets may vary). GLSL 4.00 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:8(34): error: parameter `in offset' must be a constant expression
#version 400
out vec4 c;
uniform sampler2D s;
uniform ivec2 o;
void main() {
    c = textureOffset(s, vec2(0.5), o);
}
