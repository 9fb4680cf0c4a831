// GLSL 3.30 core: uniforms declared between functions, the shared uTime uniform (same type as in the vertex stage).
#version 330 core

in float vWave;
in vec3 vNormal;
out vec4 FragColor;

vec3 baseColor(float h)
{
    return mix(vec3(0.0, 0.2, 0.5), vec3(0.6, 0.9, 1.0), h * 0.5 + 0.5);
}

uniform vec3 uSunDir;
uniform float uTime;

float sunLight(vec3 n)
{
    return max(dot(normalize(n), normalize(uSunDir)), 0.0) * (0.8 + 0.2 * sin(uTime));
}

uniform float uAmplitude;

void main()
{
    float h = vWave / max(uAmplitude, 0.001);
    FragColor = vec4(baseColor(h) * (0.3 + sunLight(vNormal)), 1.0);
}
