// A const array with an initializer in 1.10: 1.10 has no array constructors and arrays cannot be const (GLSL 1.10 §4.1.9 "Arrays")
// mesa: reject: 0:4(20): error: array constructors forbidden in GLSL 1.10 (GLSL 1.20 or GLSL ES 3.00 required)
#version 110
const float a[3] = float[3](0.25, 0.5, 0.75);
void main() { gl_FragColor = vec4(a[1]); }
