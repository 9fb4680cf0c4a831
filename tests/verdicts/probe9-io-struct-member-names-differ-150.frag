// Struct varying whose struct declarations differ in member names (link: struct types must match exactly).
// mesa: reject: error: vertex shader output `v' declared as struct `S', doesn't match in type with fragment shader input declared as struct `S'
#version 150
struct S { vec4 a; float c; };
in S v;
out vec4 fragColor;
void main() {
    fragColor = v.a * v.c;
}
