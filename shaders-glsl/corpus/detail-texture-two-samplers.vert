// GLSL 3.30 core: textured quad with a scrolling UV offset (vec2 uniform) and a float time uniform shared with the fragment stage.
#version 330 core

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUV;

uniform mat4 uMVP;
uniform vec2 uScroll;
uniform float uTime;

out vec2 vUV;

void main()
{
    vUV = aUV + uScroll * uTime;
    gl_Position = uMVP * vec4(aPos, 1.0);
}
