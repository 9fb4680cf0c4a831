// The octal uint literal `017u` (GLSL 1.30 §4.1.3 "Integers")
// mesa: accept
#version 130
void main() { uint k = 017u; gl_FragColor = vec4(k == 15u ? 0.5 : 0.25); }
