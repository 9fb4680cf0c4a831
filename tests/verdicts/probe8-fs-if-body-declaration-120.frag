// A declaration as the unbraced body of an `if` (GLSL §6.2 "Selection": the branch is a statement)
// mesa: accept
#version 120
uniform float u;
void main() { float s = 0.5; if (u > 0.5) float t = 1.0; gl_FragColor = vec4(s); }
