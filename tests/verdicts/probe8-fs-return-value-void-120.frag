// `return x;` in a void function: a void function cannot return a value (GLSL §6.4 "Jumps")
// mesa: reject: 0:5(26): error: `return' with wrong type float, in function `f' returning void
#version 120
float g = 0.0;
void f(float x) { g = x; return x; }
void main() { f(0.5); gl_FragColor = vec4(g); }
