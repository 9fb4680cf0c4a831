// GLSL 3.30 core: isampler2D and usampler2D read with texelFetch(), textureSize(), ivec2(gl_FragCoord.xy), integer-to-float casts.
#version 330 core

uniform isampler2D uLabels;
uniform usampler2D uCounts;
uniform sampler2D uColor;
uniform int uHighlight = -1;

in vec2 vUV;
out vec4 FragColor;

void main()
{
    ivec2 size = textureSize(uLabels, 0);
    ivec2 texel = clamp(ivec2(gl_FragCoord.xy), ivec2(0), size - 1);
    int label = texelFetch(uLabels, texel, 0).r;
    uint count = texelFetch(uCounts, texel / 2, 0).r;
    vec3 base = texelFetch(uColor, ivec2(vUV * vec2(textureSize(uColor, 0))), 0).rgb;
    float heat = float(count) / 255.0;
    vec3 c = (label == uHighlight) ? vec3(1.0, 1.0, 0.0) : base;
    FragColor = vec4(mix(c, vec3(heat, 0.0, 1.0 - heat), 0.5), 1.0);
}
