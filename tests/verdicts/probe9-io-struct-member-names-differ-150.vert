// Struct varying whose struct declarations differ in member names (link: struct types must match exactly).
// mesa: reject: error: vertex shader output `v' declared as struct `S', doesn't match in type with fragment shader input declared as struct `S'
#version 150
struct S { vec4 a; float b; };
out S v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v.a = vec4(1.0); v.b = 0.5;
}
