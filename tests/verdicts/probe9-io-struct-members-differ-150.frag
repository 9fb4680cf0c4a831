// The same struct varying whose struct types differ in a member type between stages (link: types must match).
// mesa: reject: error: vertex shader output `v' declared as struct `S', doesn't match in type with fragment shader input declared as struct `S'
#version 150
struct S { vec4 a; vec2 b; };
in S v;
out vec4 fragColor;
void main() {
    fragColor = v.a * v.b.x;
}
