// GLSL 4.10 core: inputs matched by layout(location) in another order and with other names, rim lighting, uniform used in both stages.
#version 410 core

layout(location = 2) in float depth;
layout(location = 0) in vec3 normalWS;
layout(location = 1) in vec3 toCamera;

uniform vec3 uCameraPos;
uniform vec3 uRimColor = vec3(0.3, 0.6, 1.0);
uniform float uRimPower = 3.0;

layout(location = 0) out vec4 outColor;

void main()
{
    vec3 N = normalize(normalWS);
    vec3 V = normalize(toCamera);
    float rim = pow(1.0 - clamp(dot(N, V), 0.0, 1.0), uRimPower);
    float fade = 1.0 - smoothstep(0.9, 1.0, depth) * step(0.0, length(uCameraPos));
    outColor = vec4(uRimColor * rim * fade + vec3(0.05), 1.0);
}
