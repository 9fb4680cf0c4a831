// A definition with an unnamed parameter that it cannot use (GLSL 1.30 grammar: parameter_declarator is optional in parameter_declaration)
// mesa: reject: 0:4(9): error: formal parameter lacks a name
#version 130
float f(float, float y) { return y * 0.5; }
void main() { gl_FragColor = vec4(f(1.0, 0.5)); }
