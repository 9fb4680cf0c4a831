// A prototype `float sin(float);` that redeclares a built-in without defining it (GLSL §6.1 "Function Definitions")
// mesa: reject: error: unresolved reference to function `sin'
#version 110
float sin(float x);
void main() { gl_FragColor = vec4(sin(0.5)); }
