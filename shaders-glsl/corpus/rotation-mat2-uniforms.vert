// GLSL 3.30 core: loose mat2, mat3x2 (2D affine) and mat4x2 uniforms, a uniform mat2 array indexed by gl_InstanceID, vec2 array uniform.
#version 330 core

layout(location = 0) in vec2 aPos;

uniform mat2 uRotation;
uniform mat3x2 uAffine;
uniform mat4x2 uProject2D;
uniform mat2 uInstanceRot[4];
uniform vec2 uInstanceOffset[4];

out vec2 vLocal;
out vec2 vProjected;

void main()
{
    vec2 p = uInstanceRot[gl_InstanceID % 4] * (uRotation * aPos);
    p = uAffine * vec3(p, 1.0) + uInstanceOffset[gl_InstanceID % 4];
    vLocal = aPos;
    vProjected = uProject2D * vec4(p, 0.0, 1.0);
    gl_Position = vec4(p, 0.0, 1.0);
}
