#version 330 core
// expect-error: 5:27 takes 2 argument
#define BLEND(a, b) mix(a, b, 0.5)
out vec4 FragColor;
void main() { FragColor = BLEND(vec4(1.0)); }
