// An array of structs as varying (GLSL 1.50 §4.3.4).
// mesa: accept
#version 150
struct S { vec4 a; float b; };
out S v[2];
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v[0].a = vec4(1.0); v[0].b = 0.5; v[1].a = vec4(0.5); v[1].b = 1.0;
}
