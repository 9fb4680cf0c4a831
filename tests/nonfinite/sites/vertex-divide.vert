// site: VertexNormal / (VertexNormal.x - VertexNormal.x)
#version 330 core
uniform mat4 MVPMatrix;
uniform mat3 NormalMatrix;
in vec4 VertexPosition;
in vec3 VertexNormal;
out vec3 Normal;
void main() {
    Normal = NormalMatrix * (VertexNormal / (VertexNormal.x - VertexNormal.x));
    gl_Position = MVPMatrix * VertexPosition;
}
