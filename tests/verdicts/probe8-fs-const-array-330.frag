// A const array initialised by an array constructor, from 1.20 (GLSL 1.20 §4.3.2 "Constant Qualifier")
// mesa: accept
#version 330
out vec4 c;
uniform int i;
const float a[3] = float[3](0.25, 0.5, 0.75);
void main() { c = vec4(a[i]); }
