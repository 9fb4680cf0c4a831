// A `void` function call used as a variable's initializer (GLSL 1.30 §4.1.1 "Void")
// mesa: reject: 0:5(15): error: initializer of type void cannot be assigned to variable of type float
#version 130
void f() { }
void main() { float x = f(); gl_FragColor = vec4(x); }
