#version 330 core
// expect-error: 8:36 LightDirecton
uniform vec3 LightDirection;
in vec3 Normal;
out vec4 FragColor;
void main() {
    vec3 n = normalize(Normal);
    float d = max(0.0, dot(n,      LightDirecton));
    FragColor = vec4(vec3(d), 1.0);
}
