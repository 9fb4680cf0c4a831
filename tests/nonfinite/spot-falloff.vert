// A student's spotlight with a soft edge: eye-space position and normal for the fragment shader.
#version 330 core
uniform mat4 MVPMatrix;
uniform mat4 MVMatrix;
uniform mat3 NormalMatrix;
in vec4 VertexColor;
in vec3 VertexNormal;
in vec4 VertexPosition;
out vec4 Color;
out vec3 Normal;
out vec3 Position;
void main() {
    Color = VertexColor;
    Normal = NormalMatrix * VertexNormal;
    Position = vec3(MVMatrix * VertexPosition);
    gl_Position = MVPMatrix * VertexPosition;
}
