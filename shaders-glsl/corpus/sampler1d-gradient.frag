// GLSL 3.30 core: sampler1D with texture() and textureLod(), textureSize() of a 1D texture, contour lines with fract().
#version 330 core

uniform sampler1D gradient;
uniform float contourCount = 10.0;

in float t;
out vec4 FragColor;

void main()
{
    vec3 smoothColor = texture(gradient, clamp(t, 0.0, 1.0)).rgb;
    float texels = float(textureSize(gradient, 0));
    vec3 banded = textureLod(gradient, floor(t * texels) / texels, 0.0).rgb;
    float line = step(0.95, fract(t * contourCount));
    FragColor = vec4(mix(smoothColor, banded, 0.5) * (1.0 - line), 1.0);
}
