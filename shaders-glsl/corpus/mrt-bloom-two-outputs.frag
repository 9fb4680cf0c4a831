// GLSL 3.30 core: two fragment outputs with layout(location = 0/1) (scene colour + bright-pass for bloom), luminance with dot().
#version 330 core

uniform vec3 uLightDir;
uniform vec3 uAlbedo;
uniform vec3 uEmissiveColor;
uniform float uBloomThreshold = 1.0;

in float vEmissive;
in vec3 vNormal;

layout(location = 0) out vec4 FragColor;
layout(location = 1) out vec4 BrightColor;

void main()
{
    float diff = max(dot(normalize(vNormal), -normalize(uLightDir)), 0.0);
    vec3 hdr = uAlbedo * diff + uEmissiveColor * vEmissive;
    FragColor = vec4(hdr, 1.0);
    float brightness = dot(hdr, vec3(0.2126, 0.7152, 0.0722));
    BrightColor = brightness > uBloomThreshold ? vec4(hdr, 1.0) : vec4(0.0, 0.0, 0.0, 1.0);
}
