// Lambertian shading: L_d = k_d I max(0, n . l), k_d from the vertex colour.
#version 330 core
uniform vec3 LightColor;      // I
uniform vec3 LightDirection;  // l, toward the light, eye space
in vec4 Color;                // k_d
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    vec3 n = normalize(Normal);
    float diffuse = max(0.0, dot(n, LightDirection));
    FragColor = vec4(Color.rgb * LightColor * diffuse, Color.a);
}
