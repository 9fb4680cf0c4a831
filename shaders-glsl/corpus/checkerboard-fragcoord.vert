// GLSL 3.30 core: plain MVP transform with object-space coordinates forwarded.
#version 330 core

layout(location = 0) in vec3 aPos;

uniform mat4 uMVP;

out vec3 vObjPos;

void main()
{
    vObjPos = aPos;
    gl_Position = uMVP * vec4(aPos, 1.0);
}
