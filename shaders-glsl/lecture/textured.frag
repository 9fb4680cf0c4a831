// Textured: the lecture's sampler example (k_d read from a texture). GLSL 3.30
// core spells texture2D(img, coord) as texture(img, coord).
#version 330 core
uniform sampler2D img;
uniform vec3 Ambient;
uniform vec3 LightColor;
uniform vec3 LightDirection;
in vec3 Normal;
in vec2 TexCoord;
out vec4 FragColor;
void main() {
    vec4 color = texture(img, TexCoord);
    float diffuse = max(0.0, dot(normalize(Normal), LightDirection));
    FragColor = vec4(color.rgb * (Ambient + LightColor * diffuse), color.a);
}
