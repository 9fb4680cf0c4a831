// GLSL 3.30 core: hemisphere lighting computed per vertex with mix() between sky and ground colour, uniform vec3 initializers.
#version 330 core

layout(location = 0) in vec3 Position;
layout(location = 1) in vec3 Normal;

uniform mat4 MVMatrix;
uniform mat4 MVPMatrix;
uniform mat3 NormalMatrix;
uniform vec3 LightPosition = vec3(0.0, 10.0, 0.0);
uniform vec3 SkyColor = vec3(0.6, 0.7, 1.0);
uniform vec3 GroundColor = vec3(0.3, 0.25, 0.2);

out vec3 Color;

void main()
{
    vec3 position = vec3(MVMatrix * vec4(Position, 1.0));
    vec3 tnorm = normalize(NormalMatrix * Normal);
    vec3 lightVec = normalize(LightPosition - position);
    float costheta = dot(tnorm, lightVec);
    float a = costheta * 0.5 + 0.5;
    Color = mix(GroundColor, SkyColor, a);
    gl_Position = MVPMatrix * vec4(Position, 1.0);
}
