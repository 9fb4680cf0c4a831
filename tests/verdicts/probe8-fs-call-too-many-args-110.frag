// A call with more arguments than any overload has (GLSL §6.1: no matching overload)
// mesa: reject: 0:5(35): error: no matching function for call to `f(float, float)'; candidates are:
#version 110
float f(float x) { return x; }
void main() { gl_FragColor = vec4(f(0.5, 0.5)); }
