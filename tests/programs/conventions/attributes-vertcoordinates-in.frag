// Attribute names with an `_in` suffix: Phong in eye space with the lecture's light names.
#version 330 core
in vec3 vertNormal;
in vec3 vertPosition;
uniform vec3 lightPosition;
uniform vec3 materialColor;
out vec4 fColor;
void main() {
    vec3 n = normalize(vertNormal);
    vec3 l = normalize(lightPosition - vertPosition);
    vec3 r = reflect(-l, n);
    vec3 v = normalize(-vertPosition);
    vec3 c = materialColor * (0.2 + 0.8 * max(dot(n, l), 0.0)) + vec3(pow(max(dot(r, v), 0.0), 16.0));
    fColor = vec4(c, 1.0);
}
