// GLSL 3.30 core: the same named (Camera camera) and nameless (Object) std140 blocks read in the fragment stage, Blinn-Phong against camera.position.
#version 330 core

layout(std140) uniform Camera {
    mat4 projection;
    mat4 view;
    vec4 position;
} camera;

layout(std140) uniform Object {
    mat4 model;
    vec4 tint;
};

uniform vec3 lightPos;

in vec3 vNormal;
in vec3 vWorldPos;
out vec4 FragColor;

void main()
{
    vec3 N = normalize(vNormal);
    vec3 L = normalize(lightPos - vWorldPos);
    vec3 V = normalize(camera.position.xyz - vWorldPos);
    vec3 H = normalize(L + V);
    float diff = max(dot(N, L), 0.0);
    float spec = pow(max(dot(N, H), 0.0), 64.0);
    FragColor = vec4(tint.rgb * (0.1 + diff) + vec3(spec), tint.a);
}
