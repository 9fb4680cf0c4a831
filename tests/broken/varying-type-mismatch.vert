#version 330 core
in vec4 VertexPosition;
out vec3 Normal;
void main() { Normal = vec3(0, 0, 1); gl_Position = VertexPosition; }
