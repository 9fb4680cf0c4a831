// GLSL 1.20: samplerCube with textureCube(), mix() and clamp(), varyings declared in a different order.
#version 120

uniform samplerCube EnvMap;

varying vec3 vRefract;
varying float vFresnel;
varying vec3 vReflect;

void main()
{
    vec3 r = textureCube(EnvMap, vReflect).rgb;
    vec3 t = textureCube(EnvMap, vRefract).rgb;
    gl_FragColor = vec4(mix(t, r, clamp(vFresnel, 0.0, 1.0)), 1.0);
}
