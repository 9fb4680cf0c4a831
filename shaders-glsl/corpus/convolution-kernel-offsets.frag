// GLSL 3.30 core: uniform vec2 offsets[9] and float kernel[9], a const float array edge kernel, int uniform selecting the kernel.
#version 330 core

uniform sampler2D screenTexture;
uniform vec2 offsets[9];
uniform float kernel[9];
uniform int useEdgeKernel;

const float edge[9] = float[](
    1.0,  1.0, 1.0,
    1.0, -8.0, 1.0,
    1.0,  1.0, 1.0
);

in vec2 uv;
out vec4 FragColor;

void main()
{
    vec3 col = vec3(0.0);
    for (int i = 0; i < 9; i++) {
        vec3 s = texture(screenTexture, uv + offsets[i]).rgb;
        float k = useEdgeKernel != 0 ? edge[i] : kernel[i];
        col += s * k;
    }
    vec3 center = texture(screenTexture, uv + offsets[4]).rgb;
    FragColor = vec4(useEdgeKernel == 2 ? center : col, 1.0);
}
