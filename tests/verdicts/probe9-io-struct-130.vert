// A struct varying before 1.50 (GLSL 1.30 §4.3.4: outputs cannot be structures).
// mesa: reject: 0:5(1): error: varying variables may not be of type struct
#version 130
struct S { vec4 a; float b; };
out S v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v.a = vec4(1.0); v.b = 0.5;
}
