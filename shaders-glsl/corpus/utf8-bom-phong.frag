// UTF-8 byte order mark before the first comment (GLSL 1.40): Phong reflection with reflect(), light and material structs.
#version 140

struct LightInfo {
    vec4 Position;
    vec3 La;
    vec3 Ld;
    vec3 Ls;
};
struct MaterialInfo {
    vec3 Ka;
    vec3 Kd;
    vec3 Ks;
    float Shininess;
};
uniform LightInfo Light;
uniform MaterialInfo Material;

in vec3 Normal;
in vec3 Position;

out vec4 FragColor;

vec3 phongModel(vec3 pos, vec3 norm)
{
    vec3 s = normalize(vec3(Light.Position) - pos);
    vec3 v = normalize(-pos);
    vec3 r = reflect(-s, norm);
    vec3 ambient = Light.La * Material.Ka;
    float sDotN = max(dot(s, norm), 0.0);
    vec3 diffuse = Light.Ld * Material.Kd * sDotN;
    vec3 spec = vec3(0.0);
    if (sDotN > 0.0)
        spec = Light.Ls * Material.Ks * pow(max(dot(r, v), 0.0), Material.Shininess);
    return ambient + diffuse + spec;
}

void main()
{
    FragColor = vec4(phongModel(Position, normalize(Normal)), 1.0);
}
