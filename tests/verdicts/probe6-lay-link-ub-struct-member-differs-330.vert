// Block members of struct types whose members differ between stages. GLSL 3.30 §4.3.7
// mesa: reject: error: uniform `s' declared as type `S' and type `S'
#version 330
struct S { vec4 b; };
uniform B { S s; };
void main() { gl_Position = s.b; }
