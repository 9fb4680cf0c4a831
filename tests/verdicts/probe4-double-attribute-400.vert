// Double-precision vertex inputs are GLSL 4.10's (GL_ARB_vertex_attrib_64bit): not in 4.00.
// mesa: reject: 0:4(1): error: vertex shader input / attribute cannot have type `dvec3'
#version 400
in dvec3 p;
void main() { gl_Position = vec4(vec3(p), 1.0); }
