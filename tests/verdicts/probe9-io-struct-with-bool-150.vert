// A struct varying containing a bool (§4.3.4: not allowed).
// mesa: accept
#version 150
struct S { vec4 a; bool b; };
flat out S v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v.a = vec4(1.0); v.b = true;
}
