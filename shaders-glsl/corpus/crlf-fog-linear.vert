// CRLF line endings (GLSL 3.30 core): linear fog vertex stage with eye-space distance, a macro split over a CRLF continuation.
#version 330 core

#define EYE_DIST(p) \
    length((p).xyz)

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vNormal;
out float vFogDist;

void main()
{
    vec4 eye = uModelView * vec4(aPos, 1.0);
    vFogDist = EYE_DIST(eye);
    vNormal = uNormalMatrix * aNormal;
    gl_Position = uProjection * eye;
}
