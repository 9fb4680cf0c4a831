// textureProjOffset with a uniform offset: the offset must be a constant expression. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:8(48): error: parameter `in offset' must be a constant expression
#version 150
out vec4 c;
uniform sampler2D s;
uniform ivec2 o;
void main() {
    c = textureProjOffset(s, vec3(0.5, 0.5, 1.0), o);
}
