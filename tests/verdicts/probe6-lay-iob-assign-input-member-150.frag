// Assigning to a member of a fragment input block is an error. GLSL 1.50 §4.3.4
// mesa: reject: 0:6(15): error: assignment to read-only variable 'vin'
#version 150
in V { vec4 a; } vin;
out vec4 color;
void main() { vin.a = vec4(1.0); color = vin.a; }
