// An output block matched by an input block of the same block name. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
in V { vec4 a; float f; } vin;
out vec4 color;
void main() { color = vin.a * vin.f; }
