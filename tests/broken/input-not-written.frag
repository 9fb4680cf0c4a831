#version 330 core
// expect-error: 5:9 not written by the vertex shader
in vec4 Color;
// the vertex shader spells it TexCoord0
in vec2 TexCoord;
out vec4 FragColor;
void main() { FragColor = Color * TexCoord.x; }
