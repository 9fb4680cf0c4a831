// GLSL 3.30 core: post-processing quad, inputs without layout(location).
#version 330 core

in vec2 aPos;
in vec2 aUV;

out vec2 uv;

void main()
{
    uv = aUV;
    gl_Position = vec4(aPos.x, aPos.y, 0.0, 1.0);
}
