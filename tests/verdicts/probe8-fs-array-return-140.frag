// A function returning `float[3]`: array return types exist from 1.20 (GLSL 1.20 §6.1 "Function Definitions")
// mesa: accept
#version 140
out vec4 c;
uniform float u;
float[3] f() { return float[3](u, u * 2.0, u * 3.0); }
void main() { float a[3] = f(); c = vec4(a[2]); }
