// An anonymous output block member clashes with a loose output of the same name. GLSL 1.50 §4.3.7
// mesa: reject: 0:5(10): error: `a' redeclared
#version 150
out V { vec4 a; };
out vec4 a;
void main() { a = vec4(1.0); gl_Position = vec4(0.0); }
