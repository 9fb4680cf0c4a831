// GLSL 3.30 core: #define constants, function-like macros, #if __VERSION__ >= 330, #ifdef GL_core_profile, multi-line macro with \ continuation, #pragma.
#version 330 core
#pragma optimize(on)
#pragma debug(off)

#define PI 3.14159265
#define TWO_PI (2.0 * PI)
#define DEG2RAD(d) ((d) * PI / 180.0)
#define WOBBLE(p, t, amp) \
    vec3((p).x, \
         (p).y + (amp) * sin((p).x * TWO_PI + (t)), \
         (p).z)

#if __VERSION__ >= 330
layout(location = 0) in vec3 aPos;
#else
in vec3 aPos;
#endif

uniform mat4 uMVP;
uniform float uTime;
uniform float uAngleDeg;

out float vHeight;

void main()
{
    float a = DEG2RAD(uAngleDeg);
    mat2 rot = mat2(cos(a), sin(a), -sin(a), cos(a));
    vec3 p = WOBBLE(aPos, uTime, 0.1);
    p.xz = rot * p.xz;
#ifdef GL_core_profile
    vHeight = p.y;
#else
    vHeight = 0.0;
#endif
    gl_Position = uMVP * vec4(p, 1.0);
}
