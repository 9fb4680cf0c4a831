// GLSL 3.30 core: uniform float weights[5] indexed with a constant and a loop variable, bool uniform choosing the blur direction, textureSize().
#version 330 core

uniform sampler2D image;
uniform bool horizontal;
uniform float weights[5];

in vec2 TexCoords;
out vec4 FragColor;

void main()
{
    vec2 tex_offset = 1.0 / vec2(textureSize(image, 0));
    vec3 result = texture(image, TexCoords).rgb * weights[0];
    vec2 dir = horizontal ? vec2(tex_offset.x, 0.0) : vec2(0.0, tex_offset.y);
    for (int i = 1; i < 5; ++i) {
        result += texture(image, TexCoords + dir * float(i)).rgb * weights[i];
        result += texture(image, TexCoords - dir * float(i)).rgb * weights[i];
    }
    FragColor = vec4(result, 1.0);
}
