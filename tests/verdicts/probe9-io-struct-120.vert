// A struct varying in 1.20 (§4.3.6: not allowed).
// mesa: reject: 0:5(1): error: varying variables may not be of type struct
#version 120
struct S { vec4 a; float b; };
varying S v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v.a = vec4(1.0); v.b = 0.5;
}
