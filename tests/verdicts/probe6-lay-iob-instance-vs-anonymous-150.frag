// An output block with an instance name matched by an input block without one. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
in V { vec4 a; };
out vec4 color;
void main() { color = a; }
