// A dvec4 vertex input arrives in GLSL 4.10 (ARB_vertex_attrib_64bit): an error in 4.00. GLSL 4.10 §4.3.4 "Inputs"
// mesa: reject: 0:4(1): error: vertex shader input / attribute cannot have type `dvec4'
#version 400
in dvec4 position;
void main() {
    gl_Position = vec4(position);
}
