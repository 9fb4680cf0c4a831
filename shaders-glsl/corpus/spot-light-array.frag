// GLSL 3.30 core: uniform LightProperties Lights[MaxLights] with bool members, copied into a local (LightProperties L = Lights[i]) and passed to a function with inout params.
#version 330 core

struct LightProperties {
    bool isEnabled;
    bool isLocal;
    bool isSpot;
    vec3 ambient;
    vec3 color;
    vec3 position;
    vec3 halfVector;
    vec3 coneDirection;
    float spotCosCutoff;
    float spotExponent;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
};

const int MaxLights = 4;
uniform LightProperties Lights[MaxLights];
uniform float Shininess;
uniform float Strength;
uniform vec3 EyeDirection;

in vec3 Normal;
in vec4 Position;
in vec4 Color;

out vec4 FragColor;

void applyLight(LightProperties L, vec3 N, vec3 P, inout vec3 scattered, inout vec3 reflected)
{
    vec3 halfVector;
    vec3 lightDirection = L.position;
    float attenuation = 1.0;
    if (L.isLocal) {
        lightDirection = lightDirection - P;
        float lightDistance = length(lightDirection);
        lightDirection = lightDirection / lightDistance;
        attenuation = 1.0 / (L.constantAttenuation
                             + L.linearAttenuation * lightDistance
                             + L.quadraticAttenuation * lightDistance * lightDistance);
        if (L.isSpot) {
            float spotCos = dot(lightDirection, -L.coneDirection);
            if (spotCos < L.spotCosCutoff)
                attenuation = 0.0;
            else
                attenuation *= pow(spotCos, L.spotExponent);
        }
        halfVector = normalize(lightDirection + EyeDirection);
    } else {
        halfVector = L.halfVector;
    }
    float diffuse = max(0.0, dot(N, lightDirection));
    float specular = max(0.0, dot(N, halfVector));
    specular = (diffuse == 0.0) ? 0.0 : pow(specular, Shininess) * Strength;
    scattered += L.ambient * attenuation + L.color * diffuse * attenuation;
    reflected += L.color * specular * attenuation;
}

void main()
{
    vec3 scatteredLight = vec3(0.0);
    vec3 reflectedLight = vec3(0.0);
    vec3 N = normalize(Normal);
    for (int i = 0; i < MaxLights; ++i) {
        LightProperties L = Lights[i];
        if (!L.isEnabled)
            continue;
        applyLight(L, N, Position.xyz, scatteredLight, reflectedLight);
    }
    vec3 rgb = min(Color.rgb * scatteredLight + reflectedLight, vec3(1.0));
    FragColor = vec4(rgb, Color.a);
}
