// A struct fragment output (error).
// mesa: reject: 0:5(1): error: fragment shader output cannot have struct or matrix type
#version 330
struct S { vec4 a; vec4 b; };
out S o;
void main() {
    o.a = vec4(1.0);
    o.b = vec4(0.5);
}
