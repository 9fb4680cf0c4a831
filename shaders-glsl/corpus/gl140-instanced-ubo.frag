// GLSL 1.40: the same nameless std140 block in the fragment stage (camera position from inverse(View)), flat int input.
#version 140

layout(std140) uniform Matrices {
    mat4 Projection;
    mat4 View;
};

uniform vec3 LightPos;
uniform vec3 Palette[4];

in vec3 vWorld;
flat in int vInstance;
in vec3 vNormal;

out vec4 FragColor;

void main()
{
    vec3 eye = inverse(View)[3].xyz;
    vec3 N = normalize(vNormal);
    vec3 L = normalize(LightPos - vWorld);
    vec3 V = normalize(eye - vWorld);
    vec3 H = normalize(L + V);
    vec3 base = Palette[vInstance % 4];
    float diff = max(dot(N, L), 0.0);
    float spec = pow(max(dot(N, H), 0.0), 32.0);
    FragColor = vec4(base * (0.1 + diff) + vec3(spec), 1.0);
}
