// An anonymous output block member clashes with a loose output of the same name. GLSL 1.50 §4.3.7
// mesa: reject: 0:5(10): error: `a' redeclared
#version 150

out vec4 color;
void main() { color = vec4(1.0); }
