// A constant index past the end of an array of uniform blocks. GLSL 3.30 §4.1.9
// mesa: reject: 0:6(23): error: array index must be < 2
#version 330
uniform B { vec4 a; } b[2];
out vec4 color;
void main() { color = b[2].a; }
