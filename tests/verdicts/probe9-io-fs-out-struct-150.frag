// A struct fragment output (GLSL 1.50 §4.3.4: fragment outputs cannot be structures; error).
// mesa: reject: 0:5(1): error: fragment shader output cannot have struct or matrix type
#version 150
struct S { vec4 a; };
out S o;
void main() {
    o.a = vec4(1.0);
}
