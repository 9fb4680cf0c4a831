// A nested struct array in an instanced block, indexed dynamically. GLSL 4.10 §4.3.7
// mesa: accept
#version 410
struct I { mat2 m; vec2 v[3]; };
struct O { I i[2]; };
uniform int k;
uniform B { O o[2]; } b;
out vec4 color;
void main() { color = vec4(b.o[k].i[1].m * b.o[0].i[k].v[2], 0.0, 1.0); }
