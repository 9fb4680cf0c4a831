// GLSL 3.30 core: terrain vertex stage forwarding splat weights and a tiled UV.
#version 330 core

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUV;
layout(location = 2) in vec3 aSplat;

uniform mat4 uMVP;
uniform float uTiling = 16.0;

out vec3 vSplat;
out vec2 vTiledUV;

void main()
{
    vSplat = aSplat;
    vTiledUV = aUV * uTiling;
    gl_Position = uMVP * vec4(aPos, 1.0);
}
