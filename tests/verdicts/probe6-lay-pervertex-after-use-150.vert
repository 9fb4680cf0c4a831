// Redeclaring gl_PerVertex after gl_Position has been used is an error. GLSL 1.50 §7.1
// mesa: reject: 0:0(0): error: redeclaration of a built-in interface block must appear before any use of any member of the interface block
#version 150
void f() { gl_Position = vec4(0.0); }
out gl_PerVertex { vec4 gl_Position; };
void main() { f(); }
