// `0xFFFFFFFF` as an int: a hex literal with all 32 bits set is -1 (GLSL §4.1.3 "Integers")
// mesa: accept
#version 410
out vec4 c;
void main() { int k = 0xFFFFFFFF; c = vec4(k == -1 ? 0.5 : 0.25); }
