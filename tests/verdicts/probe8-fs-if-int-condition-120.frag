// An int as an `if` condition: the condition must be a bool (GLSL §6.2 "Selection")
// mesa: reject: 0:5(34): error: if-statement condition must be scalar boolean
#version 120
uniform int u;
void main() { float s = 0.0; if (u) s = 0.5; gl_FragColor = vec4(s); }
