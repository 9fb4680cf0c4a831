// A struct declared after a block of the same name. GLSL 3.30 §4.3.7
// mesa: reject: 0:5(8): error: struct `S' previously defined
#version 330
uniform S { vec4 a; };
struct S { float f; };
out vec4 color;
void main() { S s = S(1.0); color = a * s.f; }
