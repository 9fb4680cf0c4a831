// A function with the name of a struct type declared before it: an error (GLSL §4.1.8 "Structures", §4.2)
// mesa: reject: 0:6(8): error: syntax error, unexpected '(', expecting ',' or ';'
#version 150
out vec4 c;
struct S { float a; };
float S(float x) { return x; }
void main() { c = vec4(S(0.5)); }
