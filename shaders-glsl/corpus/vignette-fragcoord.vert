// GLSL 3.30 core: full-screen quad with layout(location = 0) input and noperspective UV output.
#version 330 core

layout(location = 0) in vec2 aPos;

noperspective out vec2 vUV;

void main()
{
    vUV = aPos * 0.5 + 0.5;
    gl_Position = vec4(aPos, 0.0, 1.0);
}
