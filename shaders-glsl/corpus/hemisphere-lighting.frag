// GLSL 3.30 core: pass-through colour with gamma correction via pow().
#version 330 core

uniform float Gamma = 2.2;

in vec3 Color;
out vec4 FragColor;

void main()
{
    FragColor = vec4(pow(Color, vec3(1.0 / Gamma)), 1.0);
}
