// UTF-8 byte order mark before the first comment (GLSL 1.40): Phong vertex stage.
#version 140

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
