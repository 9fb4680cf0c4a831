// A struct as parameter and return type (GLSL §6.1: structures are allowed as parameters and return types)
// mesa: accept
#version 150
out vec4 c;
struct S { float a; vec2 b; };
S make(float x) { return S(x, vec2(x * 0.5)); }
float use(S s) { return s.a + s.b.y; }
void main() { c = vec4(use(make(0.25))); }
