// Indexing a const array with a constant out-of-range index (GLSL §4.1.9 "Arrays")
// mesa: reject: 0:5(35): error: array index must be < 3
#version 120
const float a[3] = float[3](0.25, 0.5, 0.75);
void main() { gl_FragColor = vec4(a[3]); }
