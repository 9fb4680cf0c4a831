// A global variable with the name of a function declared before it (GLSL §4.2 "Scoping": a name is redeclared in the same scope)
// mesa: reject: 0:5(1): error: name `f' already taken in the current scope
#version 120
float f(float x) { return x; }
float f = 0.5;
void main() { gl_FragColor = vec4(f); }
