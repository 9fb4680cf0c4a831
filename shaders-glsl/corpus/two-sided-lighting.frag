// GLSL 3.30 core: gl_FrontFacing picks front/back material and flips the normal, ADS function with out parameters.
#version 330 core

uniform vec3 LightPosition;
uniform vec3 FrontColor = vec3(0.8, 0.3, 0.2);
uniform vec3 BackColor = vec3(0.2, 0.3, 0.8);

in vec3 EyePosition;
in vec3 EyeNormal;

out vec4 FragColor;

void ads(vec3 pos, vec3 norm, out float diffuse, out float specular)
{
    vec3 s = normalize(LightPosition - pos);
    vec3 v = normalize(-pos);
    vec3 r = reflect(-s, norm);
    diffuse = max(dot(s, norm), 0.0);
    specular = diffuse > 0.0 ? pow(max(dot(r, v), 0.0), 30.0) : 0.0;
}

void main()
{
    vec3 n = normalize(EyeNormal);
    vec3 base = FrontColor;
    if (!gl_FrontFacing) {
        n = -n;
        base = BackColor;
    }
    float d, s;
    ads(EyePosition, n, d, s);
    FragColor = vec4(base * (0.1 + d) + vec3(s), 1.0);
}
