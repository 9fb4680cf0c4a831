// textureLodOffset with a non-constant offset. GLSL 4.10 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:8(42): error: parameter `in offset' must be a constant expression
#version 410
out vec4 c;
uniform sampler2D s;
uniform ivec2 o;
void main() {
    c = textureLodOffset(s, vec2(0.5), 0.0, o);
}
