// GLSL 4.00 (no profile): eye-space distance for fog, inputs with and without layout(location).
#version 400

layout(location = 0) in vec3 VertexPosition;
layout(location = 1) in vec3 VertexNormal;
in vec2 VertexTexCoord;

uniform mat4 ModelViewMatrix;
uniform mat3 NormalMatrix;
uniform mat4 MVP;

out vec3 EyePosition;
out vec3 EyeNormal;
out vec2 TexCoord;

void main()
{
    EyeNormal = normalize(NormalMatrix * VertexNormal);
    EyePosition = (ModelViewMatrix * vec4(VertexPosition, 1.0)).xyz;
    TexCoord = VertexTexCoord;
    gl_Position = MVP * vec4(VertexPosition, 1.0);
}
