// An array sized by a component of a const ivec2 `v.y` (GLSL §4.3.3 "Constant Expressions")
// mesa: accept
#version 120
const ivec2 v = ivec2(2, 3);
uniform float u[v.y];
void main() { gl_FragColor = vec4(u[2]); }
