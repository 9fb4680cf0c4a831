// `invariant v;` after v is used (GLSL §4.6.1: must precede use; error).
// mesa: reject: 0:6(1): error: variable `v' may not be redeclared `invariant' after being used
#version 130
out vec4 v;
void f() { v = vec4(1.0); }
invariant v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    f();
}
