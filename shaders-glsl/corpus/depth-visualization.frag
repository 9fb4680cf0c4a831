// GLSL 3.30 core: linearised depth from gl_FragCoord.z, no fragment inputs at all, uniforms shared with the vertex stage.
#version 330 core

uniform float uNear;
uniform float uFar;

out vec4 FragColor;

float linearizeDepth(float depth)
{
    float z = depth * 2.0 - 1.0;
    return (2.0 * uNear * uFar) / (uFar + uNear - z * (uFar - uNear));
}

void main()
{
    float depth = linearizeDepth(gl_FragCoord.z) / uFar;
    FragColor = vec4(vec3(depth), 1.0);
}
