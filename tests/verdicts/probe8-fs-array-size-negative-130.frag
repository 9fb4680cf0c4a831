// An array of size `-1`: the size must be greater than zero (GLSL §4.1.9 "Arrays")
// mesa: reject: 0:4(17): error: array size must be > 0
#version 130
uniform float u[-1];
void main() { gl_FragColor = vec4(0.5); }
