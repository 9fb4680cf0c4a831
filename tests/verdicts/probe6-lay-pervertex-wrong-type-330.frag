// A gl_PerVertex redeclaration that changes gl_Position's type is an error. GLSL 3.30 §7.1
// mesa: reject: 0:0(0): error: redeclaration of `gl_Position' has incorrect type
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
