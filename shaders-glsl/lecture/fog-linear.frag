// Fog (linear): mix a fog colour with the lit surface colour by the factor f,
// z = eye-space distance |z_e|, as old-school OpenGL does.
#version 330 core
uniform vec3 Ambient;
uniform vec3 LightColor;
uniform vec3 LightDirection;
uniform vec3 FogColor;
uniform float FogStart;
uniform float FogEnd;
in vec4 Color;
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    vec3 n = normalize(Normal);
    float diffuse = max(0.0, dot(n, normalize(LightDirection)));
    vec3 lit = Color.rgb * (Ambient + LightColor * diffuse);
    float z = abs(Position.z);
    float f = (FogEnd - z) / (FogEnd - FogStart);        // (end - z) / (end - start)
    f = clamp(f, 0.0, 1.0);
    FragColor = vec4(mix(FogColor, lit, f), Color.a);
}
