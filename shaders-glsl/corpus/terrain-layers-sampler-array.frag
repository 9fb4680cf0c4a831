// GLSL 3.30 core: a sampler array uniform sampler2D layers[3] indexed with constants, splat-weighted blend.
#version 330 core

uniform sampler2D layers[3];

in vec2 vTiledUV;
in vec3 vSplat;

out vec4 FragColor;

void main()
{
    vec3 w = vSplat / max(vSplat.x + vSplat.y + vSplat.z, 0.0001);
    vec3 grass = texture(layers[0], vTiledUV).rgb;
    vec3 rock  = texture(layers[1], vTiledUV).rgb;
    vec3 sand  = texture(layers[2], vTiledUV * 0.5).rgb;
    FragColor = vec4(grass * w.x + rock * w.y + sand * w.z, 1.0);
}
