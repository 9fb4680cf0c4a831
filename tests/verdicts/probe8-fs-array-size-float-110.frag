// An array sized by a float constant `2.0`: the size must be integral (GLSL §4.1.9 "Arrays")
// mesa: reject: 0:4(17): error: array size must be integer type
#version 110
uniform float u[2.0];
void main() { gl_FragColor = vec4(u[1]); }
