// The octal literal `010`, which is 8 (GLSL §4.1.3 "Integers": octal-constant)
// mesa: accept
#version 150
out vec4 c;
void main() { int k = 010; c = vec4(k == 8 ? 0.5 : 0.25); }
