// A struct varying before 1.50 (GLSL 1.30 §4.3.4: outputs cannot be structures).
// mesa: reject: 0:5(1): error: varying variables may not be of type struct
#version 130
struct S { vec4 a; float b; };
in S v;
void main() {
    gl_FragColor = v.a * v.b;
}
