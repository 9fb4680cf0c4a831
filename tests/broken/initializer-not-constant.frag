#version 330 core
// expect-error: 3:27 constant
uniform float Shininess = sin(0.5) * 40.0;
out vec4 FragColor;
void main() { FragColor = vec4(Shininess); }
