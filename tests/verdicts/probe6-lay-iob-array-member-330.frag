// An array member of an interface block. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
in V { vec4 a[3]; } vin;
out vec4 color;
void main() { color = vin.a[0] + vin.a[2]; }
