// An array of structs as varying (GLSL 1.50 §4.3.4).
// mesa: accept
#version 150
struct S { vec4 a; float b; };
in S v[2];
out vec4 fragColor;
void main() {
    fragColor = v[0].a * v[1].b;
}
