// An array sized by `a.length()` of a const array (GLSL §4.1.9 "Arrays": length() of a sized array is a constant)
// mesa: accept
#version 330
out vec4 c;
const float a[3] = float[3](0.25, 0.5, 0.75);
uniform float u[a.length()];
void main() { c = vec4(u[2] + a[0]); }
