// GLSL 3.30 core: bool uniform with an initializer toggling vertex animation, ! operator.
#version 330 core

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

uniform mat4 uMVP;
uniform bool uAnimate = false;
uniform float uTime;

out vec3 vNormal;

void main()
{
    vec3 p = aPos;
    if (!uAnimate) {
        p = aPos;
    } else {
        p += aNormal * 0.05 * sin(uTime * 4.0);
    }
    vNormal = aNormal;
    gl_Position = uMVP * vec4(p, 1.0);
}
