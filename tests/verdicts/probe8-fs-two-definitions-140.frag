// Two definitions of the same function signature: an error (GLSL §6.1 "Function Definitions": a function can only be defined once)
// mesa: reject: 0:6(7): error: function `f' redefined
#version 140
out vec4 c;
float f(float x) { return x; }
float f(float x) { return x * 2.0; }
void main() { c = vec4(f(0.5)); }
