// GLSL 1.20: uniform array of structs with bool members passed directly as Lights[i] to a function, const int loop bound, gl_FragColor.
#version 120

struct PointLight {
    bool enabled;
    vec3 position;
    vec3 color;
    float radius;
};

const int NumLights = 3;
uniform PointLight Lights[NumLights];
uniform vec3 Albedo = vec3(0.8);

varying vec3 EyeNormal;
varying vec3 EyePos;

vec3 shadePoint(PointLight l, vec3 n, vec3 p)
{
    if (!l.enabled)
        return vec3(0.0);
    vec3 d = l.position - p;
    float dist = length(d);
    float falloff = clamp(1.0 - dist / l.radius, 0.0, 1.0);
    return l.color * max(dot(n, d / dist), 0.0) * falloff * falloff;
}

void main()
{
    vec3 n = normalize(EyeNormal);
    vec3 c = vec3(0.03);
    for (int i = 0; i < NumLights; i++)
        c += shadePoint(Lights[i], n, EyePos);
    gl_FragColor = vec4(Albedo * c, 1.0);
}
