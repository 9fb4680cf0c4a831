#version 330 core
// expect-error: 3:14 declared with different types
uniform vec4 LightColor;
in vec3 c;
out vec4 FragColor;
void main() { FragColor = vec4(c, 1.0) * LightColor; }
