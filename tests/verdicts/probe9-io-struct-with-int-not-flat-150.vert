// A struct fragment input containing an int member without flat (GLSL 1.50 §4.3.4: must be flat; error).
// mesa: reject: 0:5(1): error: if a fragment input is (or contains) an integer, then it must be qualified with 'flat'
#version 150
struct S { vec4 a; int i; };
flat out S v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v.a = vec4(1.0); v.i = 1;
}
