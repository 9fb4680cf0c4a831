// GLSL 1.20: sampler1D colour ramp via texture1D(), smoothstep() snow line, the same uniform (with the same initializer) as the vertex shader.
#version 120

uniform sampler1D Ramp;
uniform float HeightScale = 2.0;
uniform vec3 SnowColor = vec3(0.95, 0.95, 1.0);

varying vec2 vUV;
varying float vHeight;

void main()
{
    vec3 ground = texture1D(Ramp, vHeight).rgb;
    float snow = smoothstep(0.7, 0.9, vHeight * HeightScale / 2.0);
    float grid = step(0.98, fract(vUV.x * 32.0)) * 0.2;
    gl_FragColor = vec4(mix(ground, SnowColor, snow) - grid, 1.0);
}
