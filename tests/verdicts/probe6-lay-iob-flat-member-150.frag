// A `flat int` member of an interface block. GLSL 1.50 §4.3.7, §4.3.9
// mesa: accept
#version 150
in V { flat int i; vec4 a; } vin;
out vec4 color;
void main() { color = vin.a * float(vin.i); }
