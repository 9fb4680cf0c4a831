// GLSL 3.30 core: uniform int array indexed by a flat material id, function overloading, array function parameters.
#version 330 core

layout(location = 0) in vec3 aPos;
layout(location = 1) in int aMaterial;

uniform mat4 uMVP;
uniform int uPaletteIndex[4];
uniform float uLayerHeights[4];

flat out int vPaletteSlot;
out float vShade;

float sum4(float v[4])
{
    return v[0] + v[1] + v[2] + v[3];
}

float shade(float h) { return clamp(h, 0.0, 1.0); }
float shade(vec3 p) { return shade(p.y * 0.5 + 0.5); }

void main()
{
    int m = clamp(aMaterial, 0, 3);
    vPaletteSlot = uPaletteIndex[m];
    vShade = shade(aPos) * uLayerHeights[m] / max(sum4(uLayerHeights), 0.001);
    gl_Position = uMVP * vec4(aPos, 1.0);
}
