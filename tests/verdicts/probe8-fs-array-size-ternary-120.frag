// An array sized by `true ? 2 : 3` (GLSL §4.3.3: operators on constant expressions)
// mesa: accept
#version 120
uniform float u[true ? 2 : 3];
void main() { gl_FragColor = vec4(u[1]); }
