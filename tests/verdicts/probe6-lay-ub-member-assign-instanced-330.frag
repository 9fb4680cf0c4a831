// Assigning to a member of an instanced uniform block is an error. GLSL 3.30 §4.3.5
// mesa: reject: 0:6(15): error: assignment to read-only variable 'b'
#version 330
uniform B { vec4 a; } b;
out vec4 color;
void main() { b.a = vec4(1.0); color = b.a; }
