// GLSL 3.30 core: mat2 uniform array indexed with constants, outerProduct()-free 2D pattern rotation, matrix * vector in the fragment stage.
#version 330 core

uniform mat2 uPatternRot[2];
uniform float uStripes = 10.0;

in vec2 vProjected;
in vec2 vLocal;

out vec4 FragColor;

void main()
{
    vec2 a = uPatternRot[0] * vLocal;
    vec2 b = uPatternRot[1] * vProjected;
    float s1 = step(0.5, fract(a.x * uStripes));
    float s2 = step(0.5, fract(b.y * uStripes));
    FragColor = vec4(s1, s2, s1 * s2, 1.0);
}
