// A float function with no return statement at all: the value is undefined, Mesa warns (GLSL §6.1)
// mesa: reject: 0:6(1): error: function `f' has non-void return type float, but no return statement
#version 110
uniform float u;
float g = 0.0;
float f(float x) { g = x; }
void main() { f(u); gl_FragColor = vec4(g); }
