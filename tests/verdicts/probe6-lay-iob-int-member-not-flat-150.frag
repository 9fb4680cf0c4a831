// An `int` member of a fragment input block without `flat` is an error. GLSL 1.50 §4.3.4
// mesa: reject: 0:4(12): error: if a fragment input is (or contains) an integer, then it must be qualified with 'flat'
#version 150
in V { int i; } vin;
out vec4 color;
void main() { color = vec4(float(vin.i)); }
