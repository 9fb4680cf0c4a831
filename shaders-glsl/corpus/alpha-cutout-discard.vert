// GLSL 3.30 core: foliage sway in the vertex shader with sin(), layout(location) inputs.
#version 330 core

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUV;

uniform mat4 uMVP;
uniform float uTime;
uniform float uSway = 0.1;

out vec2 vUV;

void main()
{
    vec3 p = aPos;
    p.x += sin(uTime + p.y * 3.0) * uSway * aUV.y;
    vUV = aUV;
    gl_Position = uMVP * vec4(p, 1.0);
}
