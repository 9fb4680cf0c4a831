// GLSL 3.30 core: object-space position used as 3D texture coordinate, ivec/float casts.
#version 330 core

layout(location = 0) in vec3 aPos;

uniform mat4 uMVP;
uniform vec3 uBoxMin;
uniform vec3 uBoxMax;

out vec3 vTex;

void main()
{
    vTex = (aPos - uBoxMin) / (uBoxMax - uBoxMin);
    gl_Position = uMVP * vec4(aPos, 1.0);
}
