// A struct output containing an int member, fragment input declared flat (GLSL 1.50 §4.3.4).
// mesa: accept
#version 150
struct S { vec4 a; int i; };
flat in S v;
out vec4 fragColor;
void main() {
    fragColor = v.a * float(v.i);
}
