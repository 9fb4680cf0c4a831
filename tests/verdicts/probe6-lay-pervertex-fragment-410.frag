// `in gl_PerVertex` in a fragment shader is an error (the fragment stage has no such input block). GLSL 4.10 §7.1
// mesa: reject: 0:0(0): error: gl_PerVertex input must be redeclared as gl_in[]
#version 410
in gl_PerVertex { vec4 gl_Position; };
out vec4 color;
void main() { color = gl_Position; }
