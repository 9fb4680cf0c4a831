// Cookbook family, chapter 1: a colour per vertex, turned by RotationMatrix.
#version 400
layout (location = 0) in vec3 VertexPosition;
layout (location = 1) in vec3 VertexColor;
out vec3 Color;
uniform mat4 RotationMatrix;
void main() {
    Color = VertexColor;
    gl_Position = RotationMatrix * vec4(VertexPosition * 0.8, 1.0);
}
