// GLSL 1.20: gl_FragData[0]/gl_FragData[1] multiple render targets, const array, uniform initializers, varyings in another order.
#version 120

uniform sampler2D uAlbedo;
uniform float uSpecular = 0.5;
uniform int uTint = 1;

const vec3 kTint[3] = vec3[3](vec3(1.0), vec3(1.0, 0.9, 0.8), vec3(0.8, 0.9, 1.0));

varying vec2 vUV;
varying vec3 vNormal;
varying vec3 vEyePos;

void main()
{
    vec3 albedo = texture2D(uAlbedo, vUV).rgb * kTint[uTint];
    vec3 n = normalize(vNormal);
    gl_FragData[0] = vec4(albedo, uSpecular);
    gl_FragData[1] = vec4(n * 0.5 + 0.5, length(vEyePos) / 100.0);
}
