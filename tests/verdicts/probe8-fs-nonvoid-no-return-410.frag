// A float function with no return statement at all: the value is undefined, Mesa warns (GLSL §6.1)
// mesa: reject: 0:7(1): error: function `f' has non-void return type float, but no return statement
#version 410
out vec4 c;
uniform float u;
float g = 0.0;
float f(float x) { g = x; }
void main() { f(u); c = vec4(g); }
