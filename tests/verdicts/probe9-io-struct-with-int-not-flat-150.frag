// A struct fragment input containing an int member without flat (GLSL 1.50 §4.3.4: must be flat; error).
// mesa: reject: 0:5(1): error: if a fragment input is (or contains) an integer, then it must be qualified with 'flat'
#version 150
struct S { vec4 a; int i; };
in S v;
out vec4 fragColor;
void main() {
    fragColor = v.a * float(v.i);
}
