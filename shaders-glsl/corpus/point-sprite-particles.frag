// GLSL 3.30 core: round point sprites from gl_PointCoord with discard, soft edge, gl_FragDepth written from gl_FragCoord.z.
#version 330 core

uniform sampler2D uSprite;
uniform vec3 uTint = vec3(1.0, 0.6, 0.2);

in float vAlpha;
out vec4 FragColor;

void main()
{
    vec2 pc = gl_PointCoord * 2.0 - 1.0;
    float r2 = dot(pc, pc);
    if (r2 > 1.0)
        discard;
    vec4 tex = texture(uSprite, gl_PointCoord);
    float soft = 1.0 - smoothstep(0.6, 1.0, r2);
    gl_FragDepth = gl_FragCoord.z - (1.0 - r2) * 0.001;
    FragColor = vec4(tex.rgb * uTint, tex.a * soft * vAlpha);
}
