// A vertex input array of matrices takes one location per column of each element. GLSL 1.50 §4.3.4 "Inputs"
// mesa: accept
#version 150
in mat3 m[2];
in vec4 p;
void main() {
    gl_Position = vec4(m[1] * p.xyz, 1.0);
}
