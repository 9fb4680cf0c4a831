// GLSL 3.30 core: uniform initializers of float, vec3, int, bool, mat4 and mat3 types.
#version 330 core

layout(location = 0) in vec3 aPos;

uniform mat4 uModel = mat4(1.0);
uniform mat4 uViewProj = mat4(1.0);
uniform mat3 uColorMatrix = mat3(1.0);
uniform vec3 uBaseColor = vec3(1.0, 0.5, 0.25);
uniform float uScale = 1.0;

out vec3 vColor;

void main()
{
    vColor = uColorMatrix * uBaseColor;
    gl_Position = uViewProj * uModel * vec4(aPos * uScale, 1.0);
}
