// GLSL 1.20: attributes, shadow and projector texture coordinates computed per vertex.
#version 120

attribute vec4 Position;
attribute vec3 Normal;

uniform mat4 MVP;
uniform mat4 ShadowMatrix;
uniform mat4 CookieMatrix;

varying vec4 ShadowCoord;
varying vec4 CookieCoord;
varying vec3 N;

void main()
{
    ShadowCoord = ShadowMatrix * Position;
    CookieCoord = CookieMatrix * Position;
    N = Normal;
    gl_Position = MVP * Position;
}
