// A struct member of an interface block. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
struct S { vec4 a; vec2 b; };
out V { S s; } vout;
void main() { vout.s = S(vec4(1.0), vec2(0.5)); gl_Position = vec4(0.0); }
