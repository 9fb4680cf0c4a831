// GLSL 3.30 core: Light and Material structs as uniforms, struct passed to a function, Blinn-Phong with max()/pow()/normalize().
#version 330 core

struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
};

struct Light {
    vec3 position;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

uniform Material material;
uniform Light light;
uniform vec3 viewPos;

in vec3 Normal;
in vec3 FragPos;

out vec4 FragColor;

vec3 blinnPhong(Light l, Material m, vec3 N, vec3 P, vec3 V)
{
    vec3 L = normalize(l.position - P);
    vec3 H = normalize(L + V);
    vec3 ambient = l.ambient * m.ambient;
    vec3 diffuse = l.diffuse * (max(dot(N, L), 0.0) * m.diffuse);
    vec3 specular = l.specular * (pow(max(dot(N, H), 0.0), m.shininess) * m.specular);
    return ambient + diffuse + specular;
}

void main()
{
    vec3 norm = normalize(Normal);
    vec3 viewDir = normalize(viewPos - FragPos);
    FragColor = vec4(blinnPhong(light, material, norm, FragPos, viewDir), 1.0);
}
