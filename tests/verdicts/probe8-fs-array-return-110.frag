// A function returning `float[3]`: 1.10 has no array return types nor array constructors (GLSL 1.10 §6.1.1: arrays are not allowed as the return type)
// mesa: reject: 0:6(27): error: whole array assignment forbidden in GLSL 1.10 (GLSL 1.20 or GLSL ES 3.00 required)
#version 110
uniform float u;
float[3] f() { float a[3]; a[0] = u; a[1] = u; a[2] = u; return a; }
void main() { float a[3]; a = f(); gl_FragColor = vec4(a[2]); }
