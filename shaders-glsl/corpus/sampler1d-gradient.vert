// GLSL 3.30 core: height value forwarded for a 1D colour lookup, vertex input without location.
#version 330 core

in vec3 position;

uniform mat4 mvp;
uniform float minHeight;
uniform float maxHeight;

out float t;

void main()
{
    t = (position.y - minHeight) / (maxHeight - minHeight);
    gl_Position = mvp * vec4(position, 1.0);
}
