#version 330 core
// expect-error: 3:22 too large
uniform float weights[100000000];
out vec4 FragColor;
void main() { FragColor = vec4(weights[0]); }
