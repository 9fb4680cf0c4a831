// A function that calls itself: recursion is not allowed, not even statically (GLSL §6.1 "Function Definitions")
// mesa: reject: 0:0(0): error: function `float f(float)' has static recursion
#version 120
float f(float x) { return x <= 0.0 ? 0.0 : f(x - 1.0); }
void main() { gl_FragColor = vec4(f(2.0)); }
