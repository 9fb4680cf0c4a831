// A struct defined inside a uniform block is an error. GLSL 3.30 §4.3.7
// mesa: reject: 0:4(35): error: embedded structure declarations are not allowed
#version 330
uniform B { struct S { float f; } s; };
out vec4 color;
void main() { color = vec4(s.f); }
