// LearnOpenGL family: light.position, light.direction, cutOff and outerCutOff (cosines), attenuation.
#version 330 core
out vec4 FragColor;
struct Light {
    vec3 position;
    vec3 direction;
    float cutOff;
    float outerCutOff;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float constant;
    float linear;
    float quadratic;
};
in vec3 FragPos;
in vec3 Normal;
uniform vec3 viewPos;
uniform Light light;
uniform vec3 objectColor;
void main() {
    vec3 lightDir = normalize(light.position - FragPos);
    float theta = dot(lightDir, normalize(-light.direction));
    float epsilon = light.cutOff - light.outerCutOff;
    float intensity = clamp((theta - light.outerCutOff) / epsilon, 0.0, 1.0);
    vec3 norm = normalize(Normal);
    float diff = max(dot(norm, lightDir), 0.0);
    vec3 viewDir = normalize(viewPos - FragPos);
    float spec = pow(max(dot(viewDir, reflect(-lightDir, norm)), 0.0), 32.0);
    float distance = length(light.position - FragPos);
    float attenuation = 1.0 / (light.constant + light.linear * distance + light.quadratic * (distance * distance));
    vec3 color = light.ambient * objectColor + (light.diffuse * diff * objectColor + light.specular * spec) * intensity;
    FragColor = vec4(color * attenuation, 1.0);
}
