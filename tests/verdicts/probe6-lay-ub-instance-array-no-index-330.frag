// An array of block instances used without an index: `b.a` is an error. GLSL 3.30 §4.3.7
// mesa: reject: 0:6(23): error: cannot access field `a' of non-structure / non-vector
#version 330
uniform B { vec4 a; } b[2];
out vec4 color;
void main() { color = b.a; }
