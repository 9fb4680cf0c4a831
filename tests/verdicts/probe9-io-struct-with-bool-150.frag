// A struct varying containing a bool (§4.3.4: not allowed).
// mesa: accept
#version 150
struct S { vec4 a; bool b; };
flat in S v;
out vec4 fragColor;
void main() {
    fragColor = v.b ? v.a : vec4(0.0);
}
