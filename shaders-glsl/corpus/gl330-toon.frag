// GLSL 3.30 with no profile word: cel shading with floor() quantisation, int uniform initializer, silhouette darkening.
#version 330

uniform vec3 LightPosition;
uniform vec3 Kd = vec3(0.9, 0.5, 0.3);
uniform vec3 Ka = vec3(0.1);
uniform int Levels = 4;

in vec3 Position;
in vec3 Normal;

out vec4 FragColor;

vec3 toonShade()
{
    float scaleFactor = 1.0 / float(Levels);
    vec3 s = normalize(LightPosition - Position);
    float cosine = max(0.0, dot(s, Normal));
    vec3 diffuse = Kd * floor(cosine * float(Levels)) * scaleFactor;
    return Ka + diffuse;
}

void main()
{
    float rim = dot(normalize(-Position), normalize(Normal));
    vec3 color = toonShade();
    if (rim < 0.2)
        color *= 0.2;
    FragColor = vec4(color, 1.0);
}
