// GLSL 3.30 core: alpha-tested foliage with discard, plus a dithered fade pattern from gl_FragCoord and mod().
#version 330 core

uniform sampler2D uLeaves;
uniform float uCutoff = 0.5;
uniform float uFade = 1.0;

in vec2 vUV;
out vec4 FragColor;

void main()
{
    vec4 c = texture(uLeaves, vUV);
    if (c.a < uCutoff)
        discard;
    float dither = mod(floor(gl_FragCoord.x) + floor(gl_FragCoord.y), 2.0);
    if (uFade < 1.0 && dither * 0.5 + 0.25 > uFade)
        discard;
    FragColor = vec4(c.rgb, 1.0);
}
