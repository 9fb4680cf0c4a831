#version 330 core
in vec4 VertexPosition;
noperspective out vec2 uv;
void main() { uv = VertexPosition.xy; gl_Position = VertexPosition; }
