// GLSL 3.30 core: a user function taking two samplers (base + detail map), texture() with a bias argument, uniform declared in both stages.
#version 330 core

uniform sampler2D uBase;
uniform sampler2D uDetail;
uniform float uDetailScale = 8.0;
uniform float uTime;

in vec2 vUV;
out vec4 FragColor;

vec4 blendDetail(sampler2D base, sampler2D detail, vec2 uv, float scale)
{
    vec4 b = texture(base, uv);
    vec4 d = texture(detail, uv * scale, 0.5);
    return vec4(b.rgb * d.rgb * 2.0, b.a);
}

void main()
{
    vec4 c = blendDetail(uBase, uDetail, vUV, uDetailScale);
    float pulse = 0.9 + 0.1 * sin(uTime);
    FragColor = vec4(c.rgb * pulse, c.a);
}
