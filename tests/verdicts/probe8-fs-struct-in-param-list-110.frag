// A struct declared inside a parameter list: structure definitions cannot appear in function parameters (GLSL §6.1: "Structures ... cannot be declared as parameters" in definitions)
// mesa: reject: 0:4(9): error: invalid type `S' in declaration of `s'
#version 110
float f(struct S { float a; } s) { return s.a; }
void main() { gl_FragColor = vec4(0.5); }
