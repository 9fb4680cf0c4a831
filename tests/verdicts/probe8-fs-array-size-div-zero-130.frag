// An array sized by `4 / 0`: division by zero in an array size (GLSL 1.30 §4.1.9, §5.9)
// mesa: reject: 0:4(17): error: array size must be > 0
#version 130
uniform float u[4 / 0];
void main() { gl_FragColor = vec4(u[0]); }
