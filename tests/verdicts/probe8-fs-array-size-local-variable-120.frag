// An array sized by a non-const local int (GLSL 1.20 §4.1.9 "Arrays")
// mesa: reject: 0:4(34): error: array size must be a constant valued expression
#version 120
void main() { int n = 2; float a[n]; a[0] = 0.5; gl_FragColor = vec4(a[0]); }
