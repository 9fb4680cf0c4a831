// A struct member of an interface block. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
struct S { vec4 a; vec2 b; };
in V { S s; } vin;
out vec4 color;
void main() { color = vin.s.a + vec4(vin.s.b, 0.0, 0.0); }
