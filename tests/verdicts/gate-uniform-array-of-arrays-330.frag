// Arrays of arrays arrive in GLSL 4.30, for globals as for locals. GLSL 3.30 §4.1.9 "Arrays"
// mesa: reject: 0:5(16): error: GL_ARB_arrays_of_arrays or GLSL 4.30 required for defining arrays of arrays.
#version 330
out vec4 colour;
uniform float a[2][2];
void main() {
    colour = vec4(a[1][1]);
}
