// A uniform block holding an array of structs that holds an array of structs. GLSL 1.40 §4.3.5
// mesa: accept
#version 140
struct I { vec2 v[2]; };
struct O { I i[2]; float f; };
uniform B { O o[2]; };
out vec4 color;
void main() { color = vec4(o[1].i[0].v[1], o[0].f, 1.0); }
