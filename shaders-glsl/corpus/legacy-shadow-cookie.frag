// GLSL 1.20: sampler2DShadow with shadow2D(), projective spotlight cookie with texture2DProj().
#version 120

uniform sampler2DShadow ShadowMap;
uniform sampler2D Cookie;
uniform vec3 LightDir;

varying vec4 ShadowCoord;
varying vec4 CookieCoord;
varying vec3 N;

void main()
{
    vec3 sc = ShadowCoord.xyz / ShadowCoord.w;
    float lit = shadow2D(ShadowMap, sc).r;
    vec3 cookie = texture2DProj(Cookie, CookieCoord).rgb;
    float ndl = max(dot(normalize(N), normalize(LightDir)), 0.0);
    gl_FragColor = vec4(cookie * ndl * (0.3 + 0.7 * lit), 1.0);
}
