// The uint suffix `1u` in 1.20: unsigned integers come with 1.30 (GLSL 1.30 §4.1.3 "Integers")
// mesa: reject: 0:4(15): error: initializer of type uint cannot be assigned to variable of type int
#version 120
void main() { int k = 1u; gl_FragColor = vec4(float(k) * 0.5); }
