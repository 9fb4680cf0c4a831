// The uint literal 4294967296u, one past the largest uint (GLSL §4.1.3 "Integers")
// mesa: reject: 0:5(24): error: literal value `4294967296u' out of range
#version 410
out vec4 c;
void main() { uint k = 4294967296u; c = vec4(k == 0u ? 0.5 : 0.25); }
