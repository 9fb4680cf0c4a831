// With an instance name, a member is not in the global scope: `a` alone is undeclared. GLSL 1.50 §4.3.7
// mesa: reject: 0:6(23): error: `a' undeclared
#version 150
uniform B { vec4 a; } b;
out vec4 color;
void main() { color = a; }
