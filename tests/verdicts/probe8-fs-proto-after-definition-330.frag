// A prototype repeated after the function's definition: allowed (GLSL §6.1)
// mesa: accept
#version 330
out vec4 c;
float f(float x) { return x * 0.5; }
float f(float x);
void main() { c = vec4(f(1.0)); }
