// The int literal 4294967296, which needs 33 bits: out of range (GLSL 1.30 §4.1.3 "Integers"; Mesa only warns before 1.30)
// mesa: reject: 0:4(23): error: literal value `4294967296' out of range
#version 130
void main() { int k = 4294967296; gl_FragColor = vec4(float(k) * 0.5); }
