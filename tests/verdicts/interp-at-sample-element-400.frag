// interpolateAtSample and interpolateAtOffset on an element of an input array, chosen at run time. GLSL 4.00 §8.13
// mesa: accept
#version 400
in vec3 spread[2];
uniform int k;
out vec4 FragColor;
void main() { FragColor = vec4(interpolateAtSample(spread[k], 1), interpolateAtOffset(spread[1], vec2(0.1)).x); }
