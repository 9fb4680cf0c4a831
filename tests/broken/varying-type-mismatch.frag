#version 330 core
// expect-error: 3:9 different types
in vec4 Normal;
out vec4 FragColor;
void main() { FragColor = Normal; }
