// GLSL 3.30 core: HDR scene vertex stage with emissive strength per vertex.
#version 330 core

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in float aEmissive;

uniform mat4 uModel;
uniform mat4 uViewProj;

out vec3 vNormal;
out float vEmissive;

void main()
{
    vNormal = mat3(uModel) * aNormal;
    vEmissive = aEmissive;
    gl_Position = uViewProj * uModel * vec4(aPos, 1.0);
}
