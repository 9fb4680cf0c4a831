// A uniform block and an input block may share a block name: block names are per interface. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
uniform V { vec4 u; };
in V { vec4 v; } vin;
out vec4 color;
void main() { color = u + vin.v; }
