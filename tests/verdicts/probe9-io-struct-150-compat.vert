// A struct varying (GLSL 1.50 §4.3.4: outputs may be structures).
// mesa: accept
#version 150 compatibility
struct S { vec4 a; float b; };
out S v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v.a = vec4(1.0); v.b = 0.5;
}
