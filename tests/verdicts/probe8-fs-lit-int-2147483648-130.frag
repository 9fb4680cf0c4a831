// The decimal int literal 2147483648 (no sign): one past INT_MAX, reads as INT_MIN (GLSL §4.1.3 "Integers")
// mesa: accept
#version 130
void main() { int k = 2147483648; gl_FragColor = vec4(k < 0 ? 0.5 : 0.25); }
