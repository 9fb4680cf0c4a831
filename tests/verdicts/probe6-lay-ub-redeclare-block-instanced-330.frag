// Two blocks of the same block name with different instance names in one shader. GLSL 3.30 §4.3.7
// mesa: reject: 0:5(23): error: interface block `B' with type `uniform' already taken in the current scope
#version 330
uniform B { vec4 a; } x;
uniform B { vec4 a; } y;
out vec4 color;
void main() { color = x.a + y.a; }
