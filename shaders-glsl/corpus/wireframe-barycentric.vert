// GLSL 3.30 core: barycentric coordinates chosen from gl_VertexID % 3 with a const vec3 array.
#version 330 core

layout(location = 0) in vec3 aPos;

uniform mat4 uMVP;

const vec3 kBary[3] = vec3[3](vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), vec3(0.0, 0.0, 1.0));

out vec3 vBary;

void main()
{
    vBary = kBary[gl_VertexID % 3];
    gl_Position = uMVP * vec4(aPos, 1.0);
}
