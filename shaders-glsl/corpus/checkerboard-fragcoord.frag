// GLSL 3.30 core: screen-space checkerboard from gl_FragCoord.xy with mod()/floor(), object-space 3D checker with step(), anti-aliased via fwidth().
#version 330 core

uniform float uCheckSize = 16.0;
uniform vec3 uColorA = vec3(0.9);
uniform vec3 uColorB = vec3(0.2);

in vec3 vObjPos;
out vec4 FragColor;

void main()
{
    vec2 cell = floor(gl_FragCoord.xy / uCheckSize);
    float screenChecker = mod(cell.x + cell.y, 2.0);
    vec3 q = fract(vObjPos * 4.0);
    vec3 s = step(0.5, q);
    float objChecker = mod(s.x + s.y + s.z, 2.0);
    float fw = fwidth(vObjPos.x * 4.0);
    float blend = clamp(fw, 0.0, 1.0);
    float checker = mix(objChecker, 0.5, blend);
    vec3 c = mix(uColorA, uColorB, checker);
    FragColor = vec4(c * (0.75 + 0.25 * screenChecker), 1.0);
}
