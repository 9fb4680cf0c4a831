// `return 1.0;` in main: main returns void (GLSL §6.4 "Jumps")
// mesa: reject: 0:4(41): error: `return' with wrong type float, in function `main' returning void
#version 120
void main() { gl_FragColor = vec4(0.5); return 1.0; }
