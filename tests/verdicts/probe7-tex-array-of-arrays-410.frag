// Arrays of arrays of samplers need GLSL 4.30 (or GL_ARB_arrays_of_arrays). GLSL 4.10 §4.1.9 "Arrays"
// mesa: reject: 0:5(20): error: GL_ARB_arrays_of_arrays or GLSL 4.30 required for defining arrays of arrays.
#version 410
out vec4 c;
uniform sampler2D s[2][2];
void main() {
    c = texture(s[0][1], vec2(0.5));
}
