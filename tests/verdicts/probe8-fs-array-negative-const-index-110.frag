// Indexing an array with the constant -1 (GLSL §4.1.9 "Arrays")
// mesa: reject: 0:5(35): error: error index must be >= 0
#version 110
uniform float u[2];
void main() { gl_FragColor = vec4(u[-1]); }
