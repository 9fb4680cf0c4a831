// interpolateAtOffset of a fragment input: the value at an offset from the pixel centre. GLSL 4.00 §8.13
// mesa: accept
#version 400
in vec4 colour;
out vec4 FragColor;
void main() { FragColor = interpolateAtOffset(colour, vec2(0.25, -0.25)) + interpolateAtCentroid(colour) + interpolateAtSample(colour, 0); }
