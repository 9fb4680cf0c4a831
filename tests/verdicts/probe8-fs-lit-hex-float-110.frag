// A hex float `0x1p-1`: GLSL has no hexadecimal floating-point literals (GLSL §4.1.4 "Floats")
// mesa: reject: 0:4(28): error: syntax error, unexpected NEW_IDENTIFIER, expecting ',' or ';'
#version 110
void main() { float k = 0x1p-1; gl_FragColor = vec4(k); }
