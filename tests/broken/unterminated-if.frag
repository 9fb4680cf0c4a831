#version 330 core
// expect-error: 3:1 unterminated conditional
#ifdef FANCY
out vec4 FragColor;
void main() { FragColor = vec4(1.0); }
