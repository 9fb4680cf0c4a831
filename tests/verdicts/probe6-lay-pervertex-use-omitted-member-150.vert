// Writing gl_PointSize after redeclaring gl_PerVertex without it is an error. GLSL 1.50 §7.1
// mesa: reject: 0:5(40): error: `gl_PointSize' undeclared
#version 150
out gl_PerVertex { vec4 gl_Position; };
void main() { gl_Position = vec4(0.0); gl_PointSize = 1.0; }
