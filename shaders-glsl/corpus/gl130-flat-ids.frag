// GLSL 1.30: flat integer inputs declared in another order, switch with fall-through, bitwise ops, one unlocated fragment output.
#version 130

noperspective in vec2 vScreen;
flat in uint vHash;
smooth in vec3 vColor;
flat in int vMaterial;
centroid in vec2 vLocal;
flat in ivec2 vCell;

out vec4 FragColor;

vec3 materialColor(int id)
{
    vec3 c;
    switch (id) {
    case 0:
        c = vec3(1.0, 0.2, 0.2);
        break;
    case 1:
        c = vec3(0.2, 1.0, 0.2);
        break;
    case 2:
    case 3:
        c = vec3(0.2, 0.2, 1.0);
        break;
    default:
        c = vec3(0.5);
        break;
    }
    return c;
}

void main()
{
    vec3 base = materialColor(vMaterial) * vColor;
    float noise = float(vHash & 255u) / 255.0;
    bool odd = ((vCell.x + vCell.y) & 1) == 1;
    float vignette = 1.0 - 0.5 * dot(vScreen, vScreen);
    float stripe = fract(vLocal.x * 4.0) < 0.5 ? 1.0 : 0.9;
    base *= odd ? 0.8 : 1.0;
    FragColor = vec4(base * vignette * stripe + noise * 0.05, 1.0);
}
