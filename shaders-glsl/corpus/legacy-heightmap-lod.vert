// GLSL 1.20: texture2DLod() in the vertex shader (terrain displacement), gl_MultiTexCoord0, uniform with initializer shared by both stages.
#version 120

uniform sampler2D HeightMap;
uniform float HeightScale = 2.0;

varying float vHeight;
varying vec2 vUV;

void main()
{
    vec2 uv = gl_MultiTexCoord0.st;
    float h = texture2DLod(HeightMap, uv, 0.0).r;
    vec4 p = gl_Vertex;
    p.y += h * HeightScale;
    vHeight = h;
    vUV = uv;
    gl_Position = gl_ModelViewProjectionMatrix * p;
}
