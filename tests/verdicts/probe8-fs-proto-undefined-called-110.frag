// A prototype with no definition that main calls: a link error (GLSL §6.1: a called function must be defined)
// mesa: reject: error: unresolved reference to function `f'
#version 110
float f(float x);
void main() { gl_FragColor = vec4(f(0.5)); }
