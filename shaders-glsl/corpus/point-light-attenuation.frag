// GLSL 3.30 core: struct Light with a nested struct Attenuation, 1/(kc + kl*d + kq*d^2), nested member access light.att.kq.
#version 330 core

struct Attenuation {
    float kc;
    float kl;
    float kq;
};

struct Light {
    vec3 position;
    Attenuation att;
    float intensity;
};

uniform Light light;
uniform vec3 Ambient;
uniform vec3 SurfaceColor;
uniform float Shininess;

in vec4 Position;
in vec3 Normal;

out vec4 FragColor;

float attenuate(Attenuation a, float d)
{
    return 1.0 / (a.kc + a.kl * d + a.kq * d * d);
}

void main()
{
    vec3 toLight = light.position - vec3(Position);
    float d = length(toLight);
    vec3 L = toLight / d;
    vec3 N = normalize(Normal);
    vec3 E = normalize(-Position.xyz);
    vec3 H = normalize(L + E);
    float a = attenuate(light.att, d) * light.intensity;
    float diffuse = max(0.0, dot(N, L));
    float specular = diffuse == 0.0 ? 0.0 : pow(max(0.0, dot(N, H)), Shininess);
    vec3 rgb = SurfaceColor * (Ambient + diffuse * a) + vec3(specular * a);
    FragColor = vec4(min(rgb, vec3(1.0)), 1.0);
}
