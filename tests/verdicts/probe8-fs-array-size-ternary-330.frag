// An array sized by `true ? 2 : 3` (GLSL §4.3.3: operators on constant expressions)
// mesa: accept
#version 330
out vec4 c;
uniform float u[true ? 2 : 3];
void main() { c = vec4(u[1]); }
