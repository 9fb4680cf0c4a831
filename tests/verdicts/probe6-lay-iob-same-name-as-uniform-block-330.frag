// An output block and a uniform block of the same block name in one shader. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
in V { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
