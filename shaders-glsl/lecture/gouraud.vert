// Per-vertex (Gouraud) Blinn-Phong: the colour is computed at the vertices
// and interpolated, so highlights between vertices are lost.
#version 330 core
uniform mat4 MVPMatrix;
uniform mat4 MVMatrix;
uniform mat3 NormalMatrix;
uniform vec3 Ambient;
uniform vec3 LightColor;
uniform vec3 LightDirection;
uniform vec3 SpecularColor;
uniform float Shininess;
uniform float Strength;
in vec4 VertexColor;
in vec3 VertexNormal;
in vec4 VertexPosition;
out vec4 Color;
void main() {
    vec3 n = normalize(NormalMatrix * VertexNormal);
    vec3 l = normalize(LightDirection);
    vec3 v = normalize(-(MVMatrix * VertexPosition).xyz);
    vec3 h = normalize(v + l);
    float diffuse = max(0.0, dot(n, l));
    float specular = diffuse > 0.0 ? pow(max(0.0, dot(n, h)), Shininess) : 0.0;
    vec3 rgb = Ambient * VertexColor.rgb + LightColor * VertexColor.rgb * diffuse
             + LightColor * SpecularColor * specular * Strength;
    Color = vec4(min(rgb, vec3(1.0)), VertexColor.a);
    gl_Position = MVPMatrix * VertexPosition;
}
