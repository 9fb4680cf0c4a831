// The soft edge is (cos - outer) / (inner - outer): with InnerCos == OuterCos (a hard-edged
// spot) it divides by zero — infinite inside the cone, 0/0 = NaN on its edge — and nothing
// clamps it before it is written.
#version 330 core
uniform vec3 SpotPosition;   // eye space
uniform vec3 SpotDirection;  // eye space, from the light
uniform float InnerCos;
uniform float OuterCos;
in vec4 Color;
in vec3 Normal;
in vec3 Position;
out vec4 FragColor;
void main() {
    vec3 n = normalize(Normal);
    vec3 l = normalize(SpotPosition - Position);
    float cosAngle = dot(-l, normalize(SpotDirection));
    float falloff = (cosAngle - OuterCos) / (InnerCos - OuterCos);
    float diffuse = max(dot(n, l), 0.0);
    FragColor = vec4(Color.rgb * diffuse * falloff, Color.a);
}
