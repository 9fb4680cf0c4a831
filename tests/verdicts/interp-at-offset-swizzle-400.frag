// interpolateAtOffset on a swizzle of an input: Mesa refuses a swizzled interpolant. GLSL 4.00 §8.13
// mesa: reject: 0:6(52): error: parameter `interpolant` must not be swizzled
#version 400
in vec4 colour;
out vec4 FragColor;
void main() { FragColor = vec4(interpolateAtOffset(colour.xy, vec2(0.25)), 0.0, 1.0); }
