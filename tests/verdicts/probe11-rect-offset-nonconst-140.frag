// the offset of textureOffset on sampler2DRect must be constant. GLSL 1.40 §8.7
// mesa: reject: 0:7(47): error: parameter `in offset' must be a constant expression
#version 140
uniform sampler2DRect s;
uniform int k;
out vec4 c;
void main() { c = textureOffset(s, vec2(4.0), ivec2(k, 0)); }
