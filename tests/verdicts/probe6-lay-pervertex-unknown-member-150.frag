// A gl_PerVertex redeclaration with a member that is not built in is an error. GLSL 1.50 §7.1
// mesa: reject: 0:0(0): error: redeclaration of gl_PerVertex can only include built-in variables
#version 150

out vec4 color;
void main() { color = vec4(1.0); }
