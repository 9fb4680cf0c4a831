// GLSL 3.30 core: procedural bricks with fract(), step(), mix() and vec2 uniforms for size and mortar percentage.
#version 330 core

uniform vec3 BrickColor = vec3(1.0, 0.3, 0.2);
uniform vec3 MortarColor = vec3(0.85, 0.86, 0.84);
uniform vec2 BrickSize = vec2(0.3, 0.15);
uniform vec2 BrickPct = vec2(0.9, 0.85);

in vec2 MCposition;
in float LightIntensity;

out vec4 FragColor;

void main()
{
    vec2 position = MCposition / BrickSize;
    if (fract(position.y * 0.5) > 0.5)
        position.x += 0.5;
    position = fract(position);
    vec2 useBrick = step(position, BrickPct);
    vec3 color = mix(MortarColor, BrickColor, useBrick.x * useBrick.y);
    color *= LightIntensity;
    FragColor = vec4(color, 1.0);
}
