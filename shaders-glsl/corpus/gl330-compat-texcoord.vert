// GLSL 3.30 compatibility: layout(location) inputs mixed with gl_ModelViewProjectionMatrix and gl_TexCoord[0].
#version 330 compatibility

layout(location = 0) in vec4 Position;
layout(location = 2) in vec2 UV;

void main()
{
    gl_TexCoord[0] = vec4(UV, 0.0, 1.0);
    gl_Position = gl_ModelViewProjectionMatrix * Position;
}
