// With an instance name, an input block member is not in the global scope. GLSL 1.50 §4.3.7
// mesa: reject: 0:6(23): error: `a' undeclared
#version 150
in V { vec4 a; } vin;
out vec4 color;
void main() { color = a; }
