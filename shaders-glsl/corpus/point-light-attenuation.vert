// GLSL 3.30 core: eye-space position/normal for a point light, NormalMatrix uniform.
#version 330 core

layout(location = 0) in vec4 VertexPosition;
layout(location = 1) in vec3 VertexNormal;

uniform mat4 MVMatrix;
uniform mat4 MVPMatrix;
uniform mat3 NormalMatrix;

out vec3 Normal;
out vec4 Position;

void main()
{
    Normal = normalize(NormalMatrix * VertexNormal);
    Position = MVMatrix * VertexPosition;
    gl_Position = MVPMatrix * VertexPosition;
}
