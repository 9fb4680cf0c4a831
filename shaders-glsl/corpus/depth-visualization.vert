// GLSL 3.30 core: transform only; near/far planes as uniforms shared with the fragment stage (poor man's far-plane clamp).
#version 330 core

layout(location = 0) in vec3 aPos;

uniform mat4 uMVP;
uniform float uNear;
uniform float uFar;

void main()
{
    vec4 clip = uMVP * vec4(aPos, 1.0);
    if (uFar > uNear)
        clip.z = min(clip.z, clip.w);
    gl_Position = clip;
}
