// CRLF line endings (GLSL 3.30 core): linear fog (end - d) / (end - start), errors must point at the right line.
#version 330 core

uniform vec3 uFogColor = vec3(0.7, 0.75, 0.8);
uniform float uFogStart = 10.0;
uniform float uFogEnd = 50.0;
uniform vec3 uLightDir;

in float vFogDist;
in vec3 vNormal;

out vec4 FragColor;

void main()
{
    float diff = max(dot(normalize(vNormal), -normalize(uLightDir)), 0.0);
    vec3 lit = vec3(0.6, 0.6, 0.55) * (0.2 + 0.8 * diff);
    float fog = clamp((uFogEnd - vFogDist) / (uFogEnd - uFogStart), 0.0, 1.0);
    FragColor = vec4(mix(uFogColor, lit, fog), 1.0);
}
