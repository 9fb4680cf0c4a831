// GLSL 3.30 core: uniform float Shininess = 20.0, vec3, int, bool and vec4 initializers, posterisation with an int uniform.
#version 330 core

uniform float Shininess = 20.0;
uniform vec3 c = vec3(1.0, 0.5, 0.25);
uniform int Bands = 3;
uniform bool Posterize = true;
uniform vec4 Background = vec4(0.1, 0.1, 0.1, 1.0);
uniform vec2 Highlight = vec2(0.5);

in vec3 vColor;
out vec4 FragColor;

void main()
{
    vec3 col = vColor * c;
    if (Posterize)
        col = floor(col * float(Bands)) / float(Bands);
    float spot = pow(max(1.0 - distance(gl_FragCoord.xy / 512.0, Highlight), 0.0), Shininess);
    FragColor = mix(Background, vec4(col + spot, 1.0), 0.9);
}
