// GLSL 3.30 core: vec3 palette array indexed with a flat int, a mutable global variable, local array written in a loop, const int array.
#version 330 core

uniform vec3 uPalette[8];
uniform int uRemap[8];

const int kDither[4] = int[4](0, 2, 3, 1);

flat in int vPaletteSlot;
in float vShade;

out vec4 FragColor;

vec3 gAccum = vec3(0.0);

void addLayer(vec3 c, float w)
{
    gAccum += c * w;
}

void main()
{
    float weights[3];
    for (int i = 0; i < 3; i++)
        weights[i] = 1.0 / float(i + 2);
    int slot = uRemap[vPaletteSlot & 7];
    addLayer(uPalette[slot & 7], weights[0]);
    addLayer(uPalette[(slot + 1) & 7], weights[1]);
    addLayer(uPalette[(slot + 2) & 7], weights[2]);
    ivec2 p = ivec2(gl_FragCoord.xy) & 1;
    float d = float(kDither[p.x + 2 * p.y]) / 4.0;
    FragColor = vec4(gAccum * vShade + d / 255.0, 1.0);
}
