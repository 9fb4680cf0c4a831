// A function with the name of a global variable declared before it: one name, one scope (GLSL §4.2.7 "Redeclaring Variables"; §6.1)
// mesa: reject: 0:6(7): error: function name `f' conflicts with non-function
#version 330
out vec4 c;
float f = 0.5;
float f(float x) { return x; }
void main() { c = vec4(f); }
