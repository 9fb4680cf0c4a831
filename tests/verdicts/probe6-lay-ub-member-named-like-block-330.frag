// A member named like its own block. GLSL 3.30 §4.3.7
// mesa: reject: 0:6(23): error: `B' undeclared
#version 330
uniform B { vec4 B; };
out vec4 color;
void main() { color = B; }
