// GLSL 4.10 core: layout(location) on vertex outputs (separate shader objects), gl_PerVertex usage, Fresnel rim.
#version 410 core

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

uniform mat4 uModel;
uniform mat4 uViewProj;
uniform vec3 uCameraPos;

layout(location = 0) out vec3 vWorldNormal;
layout(location = 1) out vec3 vViewDir;
layout(location = 2) out float vDepth;

void main()
{
    vec4 world = uModel * vec4(inPosition, 1.0);
    vWorldNormal = mat3(transpose(inverse(uModel))) * inNormal;
    vViewDir = uCameraPos - world.xyz;
    gl_Position = uViewProj * world;
    vDepth = gl_Position.z / gl_Position.w;
}
