// GLSL 3.30 core: bool and bvec2/bvec3/bvec4 uniforms used in if, !, &&, any(), all(), not() and bvec-to-vec conversion.
#version 330 core

uniform bool uShowNormals;
uniform bool uInvert;
uniform bvec2 uFlip;
uniform bvec3 uChannelMask;
uniform bvec4 uDebugFlags;

in vec3 vNormal;
out vec4 FragColor;

void main()
{
    vec3 n = normalize(vNormal);
    if (uFlip.x)
        n.x = -n.x;
    if (uFlip.y && !uFlip.x)
        n.y = -n.y;
    vec3 color = uShowNormals ? n * 0.5 + 0.5 : vec3(max(n.y, 0.0));
    color *= vec3(uChannelMask);
    if (!any(uChannelMask))
        color = vec3(1.0, 0.0, 1.0);
    if (uInvert && all(not(uDebugFlags.xy)))
        color = 1.0 - color;
    if (any(uDebugFlags.zw))
        color = mix(color, vec3(1.0, 0.0, 0.0), 0.5);
    FragColor = vec4(color, 1.0);
}
