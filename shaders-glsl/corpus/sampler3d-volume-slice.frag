// GLSL 3.30 core: sampler3D with texture() and textureLod(), a fixed-step ray march with a while loop and break.
#version 330 core

uniform sampler3D uVolume;
uniform vec3 uRayDir;
uniform float uThreshold = 0.3;
uniform int uSteps = 32;

in vec3 vTex;
out vec4 FragColor;

void main()
{
    vec3 p = vTex;
    vec3 stepVec = normalize(uRayDir) / float(uSteps);
    float accum = 0.0;
    int i = 0;
    while (i < uSteps) {
        float density = textureLod(uVolume, p, 0.0).r;
        if (density > uThreshold)
            accum += density * (1.0 - accum) * 0.25;
        if (accum > 0.95)
            break;
        p += stepVec;
        i++;
    }
    vec3 surface = texture(uVolume, vTex).rgb;
    FragColor = vec4(mix(surface, vec3(accum), 0.7), 1.0);
}
