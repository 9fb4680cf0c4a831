// `0x100000000`, a hex int literal of 33 bits: out of range (GLSL §4.1.3 "Integers")
// mesa: reject: 0:4(23): error: literal value `0x100000000' out of range
#version 130
void main() { int k = 0x100000000; gl_FragColor = vec4(float(k) * 0.5); }
