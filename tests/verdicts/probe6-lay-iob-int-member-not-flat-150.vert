// An `int` member of a fragment input block without `flat` is an error. GLSL 1.50 §4.3.4
// mesa: reject: 0:4(12): error: if a fragment input is (or contains) an integer, then it must be qualified with 'flat'
#version 150
out V { int i; } vout;
void main() { vout.i = 2; gl_Position = vec4(0.0); }
