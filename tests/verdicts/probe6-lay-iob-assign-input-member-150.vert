// Assigning to a member of a fragment input block is an error. GLSL 1.50 §4.3.4
// mesa: reject: 0:6(15): error: assignment to read-only variable 'vin'
#version 150
out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
