// GLSL 3.30 with no profile word: toon shading vertex stage, inputs without locations.
#version 330

in vec3 VertexPosition;
in vec3 VertexNormal;

uniform mat4 ModelViewMatrix;
uniform mat3 NormalMatrix;
uniform mat4 ProjectionMatrix;

out vec3 Position;
out vec3 Normal;

void main()
{
    Normal = normalize(NormalMatrix * VertexNormal);
    Position = vec3(ModelViewMatrix * vec4(VertexPosition, 1.0));
    gl_Position = ProjectionMatrix * vec4(Position, 1.0);
}
