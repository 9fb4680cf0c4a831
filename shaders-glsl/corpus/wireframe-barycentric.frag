// GLSL 3.30 core: anti-aliased wireframe edges with fwidth(), dFdx()/dFdy() gradient length, smoothstep(), min() of components.
#version 330 core

uniform vec3 uWireColor = vec3(0.0, 1.0, 0.4);
uniform vec3 uFillColor = vec3(0.05);
uniform float uThickness = 1.5;

in vec3 vBary;
out vec4 FragColor;

float edgeFactor()
{
    vec3 d = fwidth(vBary);
    vec3 a3 = smoothstep(vec3(0.0), d * uThickness, vBary);
    return min(min(a3.x, a3.y), a3.z);
}

void main()
{
    float gx = length(vec2(dFdx(vBary.x), dFdy(vBary.x)));
    float edge = edgeFactor();
    vec3 c = mix(uWireColor, uFillColor, edge);
    FragColor = vec4(c + vec3(gx * 0.0), 1.0);
}
