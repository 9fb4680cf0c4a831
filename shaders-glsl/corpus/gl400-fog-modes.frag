// GLSL 4.00: linear/exp/exp2 fog picked with a switch on an int uniform, fog struct, gl_FragCoord.z fallback, clamp(), mix(), exp().
#version 400

struct FogInfo {
    float maxDist;
    float minDist;
    float density;
    vec3 color;
};
uniform FogInfo Fog;
uniform int FogMode = 0;
uniform vec3 LightDirection;
uniform sampler2D Diffuse;

in vec2 TexCoord;
in vec3 EyeNormal;
in vec3 EyePosition;

layout(location = 0) out vec4 FragColor;

float fogFactor(float dist)
{
    float f;
    switch (FogMode) {
    case 0:
        f = (Fog.maxDist - dist) / (Fog.maxDist - Fog.minDist);
        break;
    case 1:
        f = exp(-Fog.density * dist);
        break;
    case 2:
        f = exp(-pow(Fog.density * dist, 2.0));
        break;
    default:
        f = 1.0 - gl_FragCoord.z;
        break;
    }
    return clamp(f, 0.0, 1.0);
}

void main()
{
    vec3 albedo = texture(Diffuse, TexCoord).rgb;
    float diff = max(dot(normalize(EyeNormal), -normalize(LightDirection)), 0.0);
    vec3 shaded = albedo * (0.15 + 0.85 * diff);
    float f = fogFactor(abs(EyePosition.z));
    FragColor = vec4(mix(Fog.color, shaded, f), 1.0);
}
