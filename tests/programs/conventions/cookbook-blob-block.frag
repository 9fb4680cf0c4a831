// Cookbook family, chapter 1: a uniform block's members get the book's values.
#version 400
in vec3 TexCoord;
layout (location = 0) out vec4 FragColor;
uniform BlobSettings {
    vec4 InnerColor;
    vec4 OuterColor;
    float RadiusInner;
    float RadiusOuter;
};
void main() {
    float dx = fract(TexCoord.x * 4.0) - 0.5;
    float dy = fract(TexCoord.y * 2.0) - 0.5;
    float dist = sqrt(dx * dx + dy * dy);
    FragColor = mix(InnerColor, OuterColor, smoothstep(RadiusInner, RadiusOuter, dist));
}
