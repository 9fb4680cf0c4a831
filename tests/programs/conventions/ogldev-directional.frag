// ogldev family: a DirectionalLight with a BaseLight, specular from gEyeWorldPos, a texture.
#version 330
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
uniform DirectionalLight gDirectionalLight;
uniform sampler2D gSampler;
uniform vec3 gEyeWorldPos;
uniform float gMatSpecularIntensity;
uniform float gSpecularPower;
void main() {
    vec3 normal = normalize(Normal0);
    vec4 ambient = vec4(gDirectionalLight.Base.Color * gDirectionalLight.Base.AmbientIntensity, 1.0);
    float diffuseFactor = dot(normal, -gDirectionalLight.Direction);
    vec4 diffuse = vec4(0.0);
    vec4 specular = vec4(0.0);
    if (diffuseFactor > 0.0) {
        diffuse = vec4(gDirectionalLight.Base.Color * gDirectionalLight.Base.DiffuseIntensity * diffuseFactor, 1.0);
        vec3 vertexToEye = normalize(gEyeWorldPos - WorldPos0);
        vec3 lightReflect = normalize(reflect(gDirectionalLight.Direction, normal));
        float specularFactor = dot(vertexToEye, lightReflect);
        if (specularFactor > 0.0)
            specular = vec4(gDirectionalLight.Base.Color * gMatSpecularIntensity * pow(specularFactor, gSpecularPower), 1.0);
    }
    FragColor = texture(gSampler, TexCoord0.xy) * (ambient + diffuse + specular);
}
