// GLSL 3.30 core: eye-space normal and position for two-sided lighting.
#version 330 core

layout(location = 0) in vec3 VertexPosition;
layout(location = 1) in vec3 VertexNormal;

uniform mat4 ModelViewMatrix;
uniform mat3 NormalMatrix;
uniform mat4 MVP;

out vec3 EyeNormal;
out vec3 EyePosition;

void main()
{
    EyeNormal = normalize(NormalMatrix * VertexNormal);
    EyePosition = vec3(ModelViewMatrix * vec4(VertexPosition, 1.0));
    gl_Position = MVP * vec4(VertexPosition, 1.0);
}
