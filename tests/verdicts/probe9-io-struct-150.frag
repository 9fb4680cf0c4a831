// A struct varying (GLSL 1.50 §4.3.4: outputs may be structures).
// mesa: accept
#version 150
struct S { vec4 a; float b; };
in S v;
out vec4 fragColor;
void main() {
    fragColor = v.a * v.b;
}
