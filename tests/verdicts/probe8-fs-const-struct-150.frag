// A const struct initialised by a constructor (GLSL §4.3.2 "Constant Qualifier"; §5.4.3 "Structure Constructors")
// mesa: accept
#version 150
out vec4 c;
struct S { float a; vec2 b; };
const S s = S(0.25, vec2(0.5));
void main() { c = vec4(s.a + s.b.x); }
