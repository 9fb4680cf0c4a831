// A uniform block holding a struct. GLSL 1.40 §4.3.5
// mesa: accept
#version 140
struct S { vec4 a; float b; };
uniform B { S s; };
out vec4 color;
void main() { color = s.a * s.b; }
