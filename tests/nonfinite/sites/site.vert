// The vertex stage of the site programs: eye-space normal and position, as the lecture's.
#version 330 core
uniform mat4 MVPMatrix;
uniform mat4 MVMatrix;
uniform mat3 NormalMatrix;
in vec4 VertexPosition;
in vec3 VertexNormal;
out vec3 Normal;
out vec4 Position;
void main() {
    Normal = NormalMatrix * VertexNormal;
    Position = MVMatrix * VertexPosition;
    gl_Position = MVPMatrix * VertexPosition;
}
