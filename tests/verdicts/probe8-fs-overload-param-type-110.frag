// Two functions of one name that differ in parameter type: overloading is allowed (GLSL §6.1 "Function Definitions")
// mesa: accept
#version 110
float f(float x) { return x; }
float f(vec2 x) { return x.x + x.y; }
void main() { gl_FragColor = vec4(f(0.25) + f(vec2(0.25))); }
