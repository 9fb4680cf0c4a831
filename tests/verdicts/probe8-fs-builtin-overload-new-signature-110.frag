// A user `float sin(float, float)`, a new signature for a built-in name: overloading a built-in (GLSL §6.1 "Function Definitions")
// mesa: reject: 0:5(51): error: no matching function for call to `sin(float)'; candidates are:
#version 110
float sin(float x, float y) { return x * y; }
void main() { gl_FragColor = vec4(sin(0.5, 0.5) + sin(0.0)); }
