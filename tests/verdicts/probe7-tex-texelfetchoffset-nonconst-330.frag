// texelFetchOffset with a uniform offset: the offset must be a constant expression. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:8(39): error: parameter `in offset' must be a constant expression
#version 330
out vec4 c;
uniform sampler2D s;
uniform ivec2 o;
void main() {
    c = texelFetchOffset(s, ivec2(1), 0, o);
}
