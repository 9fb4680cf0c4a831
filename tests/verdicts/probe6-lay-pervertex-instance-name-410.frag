// A vertex shader's gl_PerVertex redeclaration with an instance name is an error. GLSL 4.10 §7.1
// mesa: reject: 0:4(40): error: gl_PerVertex output may not be redeclared with an instance name
#version 410

out vec4 color;
void main() { color = vec4(1.0); }
