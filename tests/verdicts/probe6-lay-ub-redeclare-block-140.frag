// Redeclaring a uniform block of the same name in one shader is an error. GLSL 1.40 §4.3.5
// mesa: reject: 0:0(0): error: interface block `B' with type `uniform' already taken in the current scope
#version 140
uniform B { vec4 a; };
uniform B { vec4 b; };
out vec4 color;
void main() { color = a + b; }
