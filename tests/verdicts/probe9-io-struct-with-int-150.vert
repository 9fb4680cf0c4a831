// A struct output containing an int member, fragment input declared flat (GLSL 1.50 §4.3.4).
// mesa: accept
#version 150
struct S { vec4 a; int i; };
flat out S v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v.a = vec4(1.0); v.i = 1;
}
