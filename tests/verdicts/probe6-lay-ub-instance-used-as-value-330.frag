// A block instance used as a whole value in an expression is an error. GLSL 3.30 §4.3.7
// mesa: reject: 0:6(23): error: cannot construct `vec4' from a non-numeric data type
#version 330
uniform B { vec4 a; } b;
out vec4 color;
void main() { color = vec4(b); }
