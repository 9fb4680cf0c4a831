// GLSL 3.30 core: layout(std140) uniform block with an instance name (camera.view), plus a nameless Matrices-style block.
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

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

out vec3 vWorldPos;
out vec3 vNormal;

void main()
{
    vec4 world = model * vec4(aPos, 1.0);
    vWorldPos = world.xyz;
    vNormal = mat3(model) * aNormal;
    gl_Position = camera.projection * camera.view * world;
}
