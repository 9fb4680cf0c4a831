// interpolateAtCentroid on a uniform: the interpolant must be a shader input. GLSL 4.00 §8.13
// mesa: reject: 0:6(49): error: parameter `interpolant` must be a shader input
#version 400
uniform vec4 colour;
out vec4 FragColor;
void main() { FragColor = interpolateAtCentroid(colour); }
