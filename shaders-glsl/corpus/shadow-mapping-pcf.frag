// GLSL 3.30 core: sampler2DShadow with texture(shadowMap, vec3(uv, depth)), 3x3 PCF with textureSize(), slope-scaled bias.
#version 330 core

uniform sampler2DShadow shadowMap;
uniform vec3 lightPos;
uniform vec3 baseColor = vec3(0.8);

in VS_OUT {
    vec3 FragPos;
    vec3 Normal;
    vec4 FragPosLightSpace;
} fs_in;

out vec4 FragColor;

float shadowFactor(vec4 fragPosLightSpace, float bias)
{
    vec3 projCoords = fragPosLightSpace.xyz / fragPosLightSpace.w;
    projCoords = projCoords * 0.5 + 0.5;
    if (projCoords.z > 1.0)
        return 1.0;
    vec2 texelSize = 1.0 / vec2(textureSize(shadowMap, 0));
    float lit = 0.0;
    for (int x = -1; x <= 1; ++x) {
        for (int y = -1; y <= 1; ++y) {
            vec2 uv = projCoords.xy + vec2(x, y) * texelSize;
            lit += texture(shadowMap, vec3(uv, projCoords.z - bias));
        }
    }
    return lit / 9.0;
}

void main()
{
    vec3 normal = normalize(fs_in.Normal);
    vec3 lightDir = normalize(lightPos - fs_in.FragPos);
    float diff = max(dot(lightDir, normal), 0.0);
    float bias = max(0.05 * (1.0 - dot(normal, lightDir)), 0.005);
    float lit = shadowFactor(fs_in.FragPosLightSpace, bias);
    FragColor = vec4(baseColor * (0.2 + 0.8 * diff * lit), 1.0);
}
