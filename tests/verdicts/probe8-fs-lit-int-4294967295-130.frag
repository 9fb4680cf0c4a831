// The decimal int literal 4294967295 (no u): fits 32 bits, reads as -1 (GLSL 1.30 §4.1.3; Mesa warns)
// mesa: accept
#version 130
void main() { int k = 4294967295; gl_FragColor = vec4(k == -1 ? 0.5 : 0.25); }
