// A vertex shader's gl_PerVertex redeclaration with an instance name is an error. GLSL 4.10 §7.1
// mesa: reject: 0:4(40): error: gl_PerVertex output may not be redeclared with an instance name
#version 410
out gl_PerVertex { vec4 gl_Position; } pv;
void main() { pv.gl_Position = vec4(0.0); }
