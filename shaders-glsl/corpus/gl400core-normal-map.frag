// GLSL 4.00 core: a sampler passed to a user function vec3 sampleNormal(sampler2D map, vec2 uv), fs_in interface block with a mat3 member.
#version 400 core

uniform sampler2D diffuseMap;
uniform sampler2D normalMap;
uniform vec3 lightPos;
uniform vec3 viewPos;

in VS_OUT {
    vec3 FragPos;
    vec2 TexCoords;
    mat3 TBN;
} fs_in;

out vec4 FragColor;

vec3 sampleNormal(sampler2D map, vec2 uv)
{
    vec3 n = texture(map, uv).rgb;
    return normalize(n * 2.0 - 1.0);
}

void main()
{
    vec3 normal = normalize(fs_in.TBN * sampleNormal(normalMap, fs_in.TexCoords));
    vec3 color = texture(diffuseMap, fs_in.TexCoords).rgb;
    vec3 lightDir = normalize(lightPos - fs_in.FragPos);
    vec3 viewDir = normalize(viewPos - fs_in.FragPos);
    vec3 halfwayDir = normalize(lightDir + viewDir);
    float diff = max(dot(lightDir, normal), 0.0);
    float spec = pow(max(dot(normal, halfwayDir), 0.0), 32.0);
    FragColor = vec4(0.1 * color + diff * color + vec3(0.2) * spec, 1.0);
}
