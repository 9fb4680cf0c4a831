// GLSL 1.20: attribute/varying G-buffer pass, eye-space position and normal, non-square-free classic matrices.
#version 120

attribute vec3 aPosition;
attribute vec3 aNormal;
attribute vec2 aTexCoord;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

varying vec3 vEyePos;
varying vec3 vNormal;
varying vec2 vUV;

void main()
{
    vec4 eye = uModelView * vec4(aPosition, 1.0);
    vEyePos = eye.xyz;
    vNormal = uNormalMatrix * aNormal;
    vUV = aTexCoord;
    gl_Position = uProjection * eye;
}
