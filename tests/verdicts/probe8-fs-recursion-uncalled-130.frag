// A recursive function that main never calls: static recursion is an error even when unreachable (GLSL §6.1)
// mesa: reject: 0:0(0): error: function `float f(float)' has static recursion
#version 130
float f(float x) { return x <= 0.0 ? 0.0 : f(x - 1.0); }
void main() { gl_FragColor = vec4(0.5); }
