// An array of size 0: the size must be greater than zero (GLSL §4.1.9 "Arrays")
// mesa: reject: 0:6(23): error: array size must be > 0
#version 400
out vec4 c;
const int N = 0;
void main() { float a[N]; c = vec4(0.5); }
