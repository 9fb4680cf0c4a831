// A struct varying (GLSL 1.50 §4.3.4: outputs may be structures).
// mesa: accept
#version 150 compatibility
struct S { vec4 a; float b; };
in S v;
void main() {
    gl_FragColor = v.a * v.b;
}
