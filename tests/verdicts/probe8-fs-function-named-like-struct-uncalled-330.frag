// A function with the name of a struct type declared before it, never called: the name is already a type (GLSL §4.1.8 "Structures", §4.2 "Scoping")
// mesa: reject: 0:6(8): error: syntax error, unexpected '(', expecting ',' or ';'
#version 330
out vec4 c;
struct S { float a; };
float S(float x) { return x; }
void main() { S s = S(0.5); c = vec4(s.a); }
