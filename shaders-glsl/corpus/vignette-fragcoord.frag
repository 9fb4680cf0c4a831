// GLSL 3.30 core: vignette by window position gl_FragCoord.xy / uResolution, smoothstep(), sepia tint with a mat3 colour matrix.
#version 330 core

uniform sampler2D uScene;
uniform vec2 uResolution;
uniform float uRadius = 0.75;
uniform float uSoftness = 0.45;
uniform float uSepia = 0.0;

noperspective in vec2 vUV;
out vec4 FragColor;

const mat3 kSepia = mat3(0.393, 0.349, 0.272,
                         0.769, 0.686, 0.534,
                         0.189, 0.168, 0.131);

void main()
{
    vec3 color = texture(uScene, vUV).rgb;
    vec2 position = gl_FragCoord.xy / uResolution - vec2(0.5);
    float len = length(position);
    float vignette = smoothstep(uRadius, uRadius - uSoftness, len);
    color = mix(color, kSepia * color, uSepia);
    FragColor = vec4(color * vignette, 1.0);
}
