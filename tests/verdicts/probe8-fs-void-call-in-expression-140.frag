// A `void` function call used as an operand: void has no value (GLSL §4.1.1 "Void")
// mesa: reject: 0:6(34): error: operands to arithmetic operators must be numeric
#version 140
out vec4 c;
void f() { }
void main() { float x = 0.5; x = x + f(); c = vec4(x); }
