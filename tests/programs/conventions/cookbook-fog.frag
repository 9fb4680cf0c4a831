// Cookbook family (second edition): Light.Intensity, lower-case Fog members, linear fog.
#version 400
in vec3 Position;
in vec3 Normal;
struct LightInfo {
    vec4 position;
    vec3 intensity;
};
uniform LightInfo Light;
struct FogInfo {
    float maxDist;
    float minDist;
    vec3 color;
};
uniform FogInfo Fog;
uniform vec3 Kd;
uniform vec3 Ka;
layout (location = 0) out vec4 FragColor;
void main() {
    vec3 s = normalize(Light.position.xyz - Light.position.w * Position);
    vec3 shade = Light.intensity * (Ka + Kd * max(dot(s, normalize(Normal)), 0.0));
    float dist = abs(Position.z);
    float fogFactor = clamp((Fog.maxDist - dist) / (Fog.maxDist - Fog.minDist), 0.0, 1.0);
    FragColor = vec4(mix(Fog.color, shade, fogFactor), 1.0);
}
