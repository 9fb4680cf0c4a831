// An array of uniform blocks indexed with a uniform (non-constant) before 4.00. GLSL 3.30 §4.3.7
// mesa: reject: 0:7(23): error: uniform block array index must be constant
#version 330
uniform int i;
uniform B { vec4 a; } b[2];
out vec4 color;
void main() { color = b[i].a; }
