// GLSL 3.30 core: world-space vertex stage for a flashlight, uniform camera position shared with the fragment stage.
#version 330 core

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

uniform mat4 model;
uniform mat4 viewProjection;
uniform vec3 cameraPos;

out vec3 worldPos;
out vec3 worldNormal;
out float camDistance;

void main()
{
    vec4 wp = model * vec4(aPos, 1.0);
    worldPos = wp.xyz;
    worldNormal = mat3(model) * aNormal;
    camDistance = distance(cameraPos, wp.xyz);
    gl_Position = viewProjection * wp;
}
