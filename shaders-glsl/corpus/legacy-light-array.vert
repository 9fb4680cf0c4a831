// GLSL 1.20: varyings for a per-fragment light loop, attribute inputs, uniform mat4/mat3 transforms.
#version 120

attribute vec3 Position;
attribute vec3 Normal;

uniform mat4 ModelView;
uniform mat4 Projection;
uniform mat3 NormalMatrix;

varying vec3 EyePos;
varying vec3 EyeNormal;

void main()
{
    vec4 e = ModelView * vec4(Position, 1.0);
    EyePos = e.xyz;
    EyeNormal = NormalMatrix * Normal;
    gl_Position = Projection * e;
}
