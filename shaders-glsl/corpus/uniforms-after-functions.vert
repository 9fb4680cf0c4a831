// GLSL 3.30 core: loose uniforms declared after a function definition and only used by later functions; one uniform also declared in the fragment stage.
#version 330 core

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

out vec3 vNormal;
out float vWave;

float wave(float x, float amp)
{
    return amp * sin(x);
}

uniform float uTime;
uniform float uAmplitude;

vec3 displace(vec3 p)
{
    return p + vec3(0.0, wave(p.x * 2.0 + uTime, uAmplitude), 0.0);
}

uniform mat4 uMVP;

void main()
{
    vec3 p = displace(aPos);
    vWave = p.y - aPos.y;
    vNormal = aNormal;
    gl_Position = uMVP * vec4(p, 1.0);
}
