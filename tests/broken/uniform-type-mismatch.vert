#version 330 core
uniform vec3 LightColor;
in vec4 VertexPosition;
out vec3 c;
void main() { c = LightColor; gl_Position = VertexPosition; }
