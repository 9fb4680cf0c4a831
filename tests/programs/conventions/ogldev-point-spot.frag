// ogldev family: gPointLights[] and gSpotLights[] counted by gNumPointLights and gNumSpotLights,
// attenuation Constant/Linear/Exp, a spot's Cutoff as a cosine, the material's colours.
#version 330
const int MAX_POINT_LIGHTS = 2;
const int MAX_SPOT_LIGHTS = 2;
in vec2 TexCoord0;
in vec3 Normal0;
in vec3 WorldPos0;
out vec4 FragColor;
struct BaseLight {
    vec3 Color;
    float AmbientIntensity;
    float DiffuseIntensity;
};
struct DirectionalLight {
    BaseLight Base;
    vec3 Direction;
};
struct Attenuation {
    float Constant;
    float Linear;
    float Exp;
};
struct PointLight {
    BaseLight Base;
    vec3 Position;
    Attenuation Atten;
};
struct SpotLight {
    PointLight Base;
    vec3 Direction;
    float Cutoff;
};
struct Material {
    vec3 AmbientColor;
    vec3 DiffuseColor;
    vec3 SpecularColor;
};
uniform int gNumPointLights;
uniform int gNumSpotLights;
uniform DirectionalLight gDirectionalLight;
uniform PointLight gPointLights[MAX_POINT_LIGHTS];
uniform SpotLight gSpotLights[MAX_SPOT_LIGHTS];
uniform Material gMaterial;
uniform vec3 gEyeWorldPos;
uniform float gSpecularPower;
vec3 lightInternal(BaseLight light, vec3 lightDirection, vec3 normal) {
    vec3 color = light.Color * light.AmbientIntensity * gMaterial.AmbientColor;
    float diffuseFactor = dot(normal, -lightDirection);
    if (diffuseFactor > 0.0) {
        color += light.Color * light.DiffuseIntensity * gMaterial.DiffuseColor * diffuseFactor;
        vec3 vertexToEye = normalize(gEyeWorldPos - WorldPos0);
        float specularFactor = dot(vertexToEye, normalize(reflect(lightDirection, normal)));
        if (specularFactor > 0.0)
            color += light.Color * gMaterial.SpecularColor * pow(specularFactor, gSpecularPower);
    }
    return color;
}
vec3 pointLight(PointLight l, vec3 normal) {
    vec3 lightDirection = WorldPos0 - l.Position;
    float distance = length(lightDirection);
    vec3 color = lightInternal(l.Base, normalize(lightDirection), normal);
    return color / (l.Atten.Constant + l.Atten.Linear * distance + l.Atten.Exp * distance * distance);
}
vec3 spotLight(SpotLight l, vec3 normal) {
    vec3 lightToPixel = normalize(WorldPos0 - l.Base.Position);
    float spotFactor = dot(lightToPixel, l.Direction);
    if (spotFactor > l.Cutoff)
        return pointLight(l.Base, normal) * (1.0 - (1.0 - spotFactor) / (1.0 - l.Cutoff));
    return vec3(0.0);
}
void main() {
    vec3 normal = normalize(Normal0);
    vec3 total = lightInternal(gDirectionalLight.Base, gDirectionalLight.Direction, normal);
    for (int i = 0; i < gNumPointLights; i++)
        total += pointLight(gPointLights[i], normal);
    for (int i = 0; i < gNumSpotLights; i++)
        total += spotLight(gSpotLights[i], normal);
    FragColor = vec4(total, 1.0);
}
