// An array-of-arrays member needs 4.30 (GL_ARB_arrays_of_arrays). GLSL 4.00 §4.1.9
// mesa: reject: 0:4(19): error: GL_ARB_arrays_of_arrays or GLSL 4.30 required for defining arrays of arrays.
#version 400
uniform B { vec4 a[2][2]; };
out vec4 color;
void main() { color = a[1][1]; }
