// A `const int` as the size of an array of block instances. GLSL 3.30 §4.1.9
// mesa: accept
#version 330
const int N = 2;
uniform B { vec4 a; } b[N];
out vec4 color;
void main() { color = b[N - 1].a; }
