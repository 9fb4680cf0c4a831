// A block named like a struct: block names may not be used at global scope for anything else. GLSL 1.40 §4.3.5
// mesa: reject: 0:5(11): error: syntax error, unexpected '{', expecting ',' or ';'
#version 140
struct S { float f; };
uniform S { vec4 a; };
out vec4 color;
void main() { S s = S(1.0); color = a * s.f; }
