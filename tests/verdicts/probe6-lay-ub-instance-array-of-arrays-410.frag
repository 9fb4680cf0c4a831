// An array of arrays of block instances needs 4.30 (GL_ARB_arrays_of_arrays). GLSL 4.10 §4.1.9
// mesa: reject: 0:4(24): error: GL_ARB_arrays_of_arrays or GLSL 4.30 required for defining arrays of arrays.
#version 410
uniform B { vec4 a; } b[2][2];
out vec4 color;
void main() { color = b[1][1].a; }
