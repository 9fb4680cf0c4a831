// An array sized by a uniform int: the size must be a constant expression (GLSL §4.1.9 "Arrays")
// mesa: reject: 0:5(23): error: array size must be a constant valued expression
#version 110
uniform int n;
void main() { float a[n]; a[0] = 0.5; gl_FragColor = vec4(a[0]); }
