#version 330 core
// expect-error: 3:16 interpolation
smooth in vec2 uv;
out vec4 FragColor;
void main() { FragColor = vec4(uv, 0.0, 1.0); }
