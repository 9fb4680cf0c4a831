#version 330 core
// expect-error: 3:27 initializer
uniform vec3 LightColor = vec4(1.0);
out vec4 FragColor;
void main() { FragColor = vec4(LightColor, 1.0); }
