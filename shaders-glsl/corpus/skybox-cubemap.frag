// GLSL 3.30 core: samplerCube with texture() and textureLod(), exposure tone mapping with exp().
#version 330 core

uniform samplerCube skybox;
uniform float exposure = 1.0;
uniform float blurLevel = 0.0;

in vec3 TexCoords;
out vec4 FragColor;

void main()
{
    vec3 sharp = texture(skybox, TexCoords).rgb;
    vec3 blurred = textureLod(skybox, TexCoords, blurLevel).rgb;
    vec3 hdr = mix(sharp, blurred, clamp(blurLevel, 0.0, 1.0));
    FragColor = vec4(vec3(1.0) - exp(-hdr * exposure), 1.0);
}
