// Phong specular: r = reflect(l, n), L_s = k_s I max(0, r . v)^p, plus
// ambient and Lambertian terms.
#version 330 core
uniform vec3 Ambient;         // k_a I_a
uniform vec3 LightColor;      // I
uniform vec3 LightDirection;  // toward the light, eye space
uniform vec3 SpecularColor;   // k_s
uniform float Shininess;      // p
in vec4 Color;                // k_d
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    vec3 n = normalize(Normal);
    vec3 l = normalize(LightDirection);
    vec3 v = normalize(-Position.xyz);   // toward the eye
    vec3 r = reflect(-l, n);             // mirror direction of the light
    float diffuse = max(0.0, dot(n, l));
    float specular = 0.0;
    if (diffuse > 0.0)
        specular = pow(max(0.0, dot(r, v)), Shininess);
    vec3 rgb = Ambient * Color.rgb + LightColor * (Color.rgb * diffuse + SpecularColor * specular);
    FragColor = vec4(min(rgb, vec3(1.0)), Color.a);
}
