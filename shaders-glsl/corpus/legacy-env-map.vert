// GLSL 1.20: gl_ModelViewMatrix, gl_ProjectionMatrix, gl_NormalMatrix, reflect(), refract(), Fresnel term, uniform initializer.
#version 120

uniform float Eta = 0.66;

varying vec3 vReflect;
varying vec3 vRefract;
varying float vFresnel;

void main()
{
    vec4 eyePos = gl_ModelViewMatrix * gl_Vertex;
    vec3 I = normalize(eyePos.xyz);
    vec3 N = normalize(gl_NormalMatrix * gl_Normal);
    vReflect = reflect(I, N);
    vRefract = refract(I, N, Eta);
    vFresnel = pow(1.0 - max(dot(-I, N), 0.0), 5.0);
    gl_Position = gl_ProjectionMatrix * eyePos;
}
