// ogldev family (the newer tutorials): the light's Direction and gCameraLocalPos in local space.
#version 330
in vec2 TexCoord0;
in vec3 Normal0;
in vec3 LocalPos0;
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
struct Material {
    vec3 AmbientColor;
    vec3 DiffuseColor;
    vec3 SpecularColor;
};
uniform DirectionalLight gDirectionalLight;
uniform Material gMaterial;
uniform sampler2D gSampler;
uniform vec3 gCameraLocalPos;
void main() {
    vec3 normal = normalize(Normal0);
    BaseLight light = gDirectionalLight.Base;
    vec3 color = light.Color * light.AmbientIntensity * gMaterial.AmbientColor;
    float diffuseFactor = dot(normal, -gDirectionalLight.Direction);
    if (diffuseFactor > 0.0) {
        color += light.Color * light.DiffuseIntensity * gMaterial.DiffuseColor * diffuseFactor;
        vec3 pixelToCamera = normalize(gCameraLocalPos - LocalPos0);
        float specularFactor = dot(pixelToCamera, normalize(reflect(gDirectionalLight.Direction, normal)));
        if (specularFactor > 0.0)
            color += light.Color * gMaterial.SpecularColor * pow(specularFactor, 20.0);
    }
    FragColor = texture(gSampler, TexCoord0) * vec4(color, 1.0);
}
