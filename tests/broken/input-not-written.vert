#version 330 core
in vec4 VertexPosition;
out vec4 Color;
void main() { Color = vec4(1); gl_Position = VertexPosition; }
