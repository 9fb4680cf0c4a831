// A vertex shader may read back a member of its own output block. GLSL 3.30 §4.3.6
// mesa: accept
#version 330
in V { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
