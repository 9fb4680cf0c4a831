// the component of textureGather on sampler2DRect must be constant. GLSL 4.00 §8.9.3
// mesa: reject: 0:7(47): error: parameter `in comp' must be a constant expression
#version 400
uniform sampler2DRect s;
uniform int k;
out vec4 c;
void main() { c = textureGather(s, vec2(1.0), k); }
