// An array sized by `const int n = int(2.5)` (GLSL §4.3.3: constructors of constant expressions)
// mesa: accept
#version 110
const int n = int(2.5);
uniform float u[n];
void main() { gl_FragColor = vec4(u[1]); }
