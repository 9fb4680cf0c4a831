// An array sized by the sequence expression `(1, 2)`: the comma operator is excluded from constant expressions? (GLSL 1.20 §4.3.3)
// mesa: reject: 0:4(18): error: array size must be a constant valued expression
#version 120
uniform float u[(1, 2)];
void main() { gl_FragColor = vec4(u[1]); }
