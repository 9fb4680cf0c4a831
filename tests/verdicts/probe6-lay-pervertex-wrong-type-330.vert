// A gl_PerVertex redeclaration that changes gl_Position's type is an error. GLSL 3.30 §7.1
// mesa: reject: 0:0(0): error: redeclaration of `gl_Position' has incorrect type
#version 330
out gl_PerVertex { vec3 gl_Position; };
void main() { gl_Position = vec3(0.0); }
