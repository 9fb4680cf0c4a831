// GLSL 3.30 core: particle system with gl_PointSize scaled by distance and an age-based fade.
#version 330 core

layout(location = 0) in vec3 aPos;
layout(location = 1) in float aAge;

uniform mat4 uView;
uniform mat4 uProjection;
uniform float uPointScale = 200.0;
uniform float uLifetime = 3.0;

out float vAlpha;

void main()
{
    vec4 eye = uView * vec4(aPos, 1.0);
    vAlpha = 1.0 - clamp(aAge / uLifetime, 0.0, 1.0);
    gl_PointSize = uPointScale / max(-eye.z, 0.1);
    gl_Position = uProjection * eye;
}
