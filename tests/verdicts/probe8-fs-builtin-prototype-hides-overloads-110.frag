// A user overload `float abs(bool)` declared, then the built-in `abs(float)` called (GLSL 1.10 §6.1 "Function Definitions": user functions and built-ins of one name)
// mesa: reject: 0:6(35): error: no matching function for call to `abs(float)'; candidates are:
#version 110
float abs(bool b) { return b ? 1.0 : 0.0; }
uniform float u;
void main() { gl_FragColor = vec4(abs(u) + abs(true)); }
