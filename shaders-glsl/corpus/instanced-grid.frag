// GLSL 3.30 core: flat int instance id used with bitwise &, highlight of a picked instance, one unlocated output.
#version 330 core

uniform int uPicked = -1;

in vec3 vColor;
flat in int vInstance;

out vec4 FragColor;

void main()
{
    vec3 c = vColor;
    if ((vInstance & 1) == 1)
        c *= 0.85;
    if (vInstance == uPicked)
        c = vec3(1.0);
    FragColor = vec4(c, 1.0);
}
