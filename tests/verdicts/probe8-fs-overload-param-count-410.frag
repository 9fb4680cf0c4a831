// Two functions of one name that differ in parameter count: overloading is allowed (GLSL §6.1)
// mesa: accept
#version 410
out vec4 c;
float f(float x) { return x; }
float f(float x, float y) { return x * y; }
void main() { c = vec4(f(0.25) + f(0.5, 0.5)); }
