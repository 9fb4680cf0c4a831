// A call through a prototype to a function defined after main: allowed (GLSL §6.1 "Function Definitions")
// mesa: accept
#version 150
out vec4 c;
float f(float x);
void main() { c = vec4(f(0.5)); }
float f(float x) { return x * 0.5; }
