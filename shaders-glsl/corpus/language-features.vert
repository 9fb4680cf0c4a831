// GLSL 3.30 core: precision mediump float, in/out/inout params, const arrays, do-while, ternary chains, swizzle writes (pos.sq = dup.bg), int/float casts.
#version 330 core
precision mediump float;

layout(location = 0) in vec4 aPos;
layout(location = 1) in vec4 aExtra;

uniform mat4 uMVP;
uniform int uIterations = 3;

const int kCount = 4;
const float kScales[kCount] = float[kCount](1.0, 0.5, 0.25, 0.125);

out vec4 vData;
flat out int vSteps;

void accumulate(in float x, inout float sum, out int steps)
{
    steps = 0;
    do {
        sum += x * kScales[steps % kCount];
        steps++;
    } while (steps < uIterations);
}

void main()
{
    vec4 pos = aPos;
    vec4 dup = aExtra;
    pos.sq = dup.bg;
    float sum = 0.0;
    int steps;
    accumulate(pos.x, sum, steps);
    vData = vec4(sum, float(steps), pos.yz);
    vSteps = steps > 2 ? 2 : (steps > 0 ? 1 : 0);
    gl_Position = uMVP * vec4(pos.xyz, 1.0);
}
