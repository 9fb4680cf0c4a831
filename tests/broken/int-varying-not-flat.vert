#version 330 core
in vec4 VertexPosition;
flat out int MaterialId;
void main() { MaterialId = 3; gl_Position = VertexPosition; }
