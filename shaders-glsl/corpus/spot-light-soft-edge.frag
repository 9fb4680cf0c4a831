// GLSL 3.30 core: SpotLight struct with inner/outer cone cosines, smoothstep() soft edge, clamp(), uniform declared in both stages.
#version 330 core

struct SpotLight {
    vec3 position;
    vec3 direction;
    float cutOff;
    float outerCutOff;
    vec3 color;
};

uniform SpotLight spot;
uniform vec3 cameraPos;
uniform vec3 objectColor;

in float camDistance;
in vec3 worldNormal;
in vec3 worldPos;

out vec4 FragColor;

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 L = normalize(spot.position - worldPos);
    float theta = dot(L, normalize(-spot.direction));
    float epsilon = spot.cutOff - spot.outerCutOff;
    float intensity = clamp((theta - spot.outerCutOff) / epsilon, 0.0, 1.0);
    float soft = smoothstep(spot.outerCutOff, spot.cutOff, theta);
    vec3 V = normalize(cameraPos - worldPos);
    vec3 R = reflect(-L, N);
    float spec = pow(max(dot(V, R), 0.0), 16.0);
    float diff = max(dot(N, L), 0.0);
    vec3 lit = spot.color * (diff + spec) * intensity * soft;
    float distFade = 1.0 / (1.0 + 0.01 * camDistance);
    FragColor = vec4((0.05 + lit) * objectColor * distFade, 1.0);
}
