// A prototype and a definition that differ only in return type: an error (GLSL 1.10 §6.1 "Function Definitions": return types must match)
// mesa: reject: 0:6(5): error: function `f' return type doesn't match prototype
#version 150
out vec4 c;
float f(float x);
int f(float x) { return int(x); }
void main() { c = vec4(float(f(0.5))); }
