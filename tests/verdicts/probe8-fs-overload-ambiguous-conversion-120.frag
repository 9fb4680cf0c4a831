// `f(float, int)` and `f(int, float)` called with two ints: both need one conversion, so the call is ambiguous (GLSL 1.20 §6.1; GLSL 4.00 §6.1 "Function Definitions")
// mesa: reject: 0:6(35): error: no matching function for call to `f(int, int)'; candidates are:
#version 120
float f(float a, int b) { return a; }
float f(int a, float b) { return b; }
void main() { gl_FragColor = vec4(f(1, 1)); }
