// A member of an anonymous block named like a function declared later. GLSL 3.30 §4.2.7 (one name space for variables and functions)
// mesa: reject: 0:5(6): error: function name `f' conflicts with non-function
#version 330
uniform B { vec4 f; };
vec4 f() { return vec4(1.0); }
out vec4 color;
void main() { color = f; }
