// GLSL 1.50 compatibility: Blinn-Phong with user inputs plus gl_Color and gl_FragColor.
#version 150 compatibility

uniform vec3 LightPosition;
uniform float Shininess;

in vec3 vEyePos;
in vec3 vNormal;

void main()
{
    vec3 N = normalize(vNormal);
    vec3 L = normalize(LightPosition - vEyePos);
    vec3 V = normalize(-vEyePos);
    vec3 H = normalize(L + V);
    float diff = max(dot(N, L), 0.0);
    float spec = diff > 0.0 ? pow(max(dot(N, H), 0.0), Shininess) : 0.0;
    gl_FragColor = vec4(gl_Color.rgb * diff + vec3(spec), gl_Color.a);
}
