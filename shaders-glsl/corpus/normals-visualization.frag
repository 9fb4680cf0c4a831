// GLSL 3.30 core: normal-to-colour mapping n*0.5+0.5, flat vec3 input, facet normal from cross(dFdx, dFdy) of a reconstructed position.
#version 330 core

uniform int uMode = 0;

flat in vec3 vFaceNormal;
in vec3 vNormal;

out vec4 FragColor;

void main()
{
    vec3 n;
    if (uMode == 0) {
        n = normalize(vNormal);
    } else if (uMode == 1) {
        n = normalize(vFaceNormal);
    } else {
        vec3 p = vec3(gl_FragCoord.xy, gl_FragCoord.z * 100.0);
        n = normalize(cross(dFdx(p), dFdy(p)));
    }
    FragColor = vec4(n * 0.5 + 0.5, 1.0);
}
