// Writing gl_PointSize after redeclaring gl_PerVertex without it is an error. GLSL 1.50 §7.1
// mesa: reject: 0:5(40): error: `gl_PointSize' undeclared
#version 150

out vec4 color;
void main() { color = vec4(1.0); }
