// Textured, lit by one directional light: texture coordinates pass through.
#version 330 core
uniform mat4 MVPMatrix;
uniform mat3 NormalMatrix;
in vec4 VertexPosition;
in vec3 VertexNormal;
in vec2 VertexTexCoord;
out vec3 Normal;
out vec2 TexCoord;
void main() {
    Normal = normalize(NormalMatrix * VertexNormal);
    TexCoord = VertexTexCoord;
    gl_Position = MVPMatrix * VertexPosition;
}
