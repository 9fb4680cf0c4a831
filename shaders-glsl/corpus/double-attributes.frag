#version 410
// The fragment stage of double-attributes.vert: the colour it computed in double precision.
in vec3 Color;
out vec4 FragColor;

void main()
{
    FragColor = vec4(Color, 1.0);
}
