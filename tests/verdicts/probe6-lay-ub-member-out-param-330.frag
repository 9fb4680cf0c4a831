// A uniform block member passed as an `out` argument is an error. GLSL 3.30 §6.1.1
// mesa: reject: 0:7(17): error: function parameter 'out v' references the read-only variable 'a'
#version 330
uniform B { vec4 a; };
void f(out vec4 v) { v = vec4(1.0); }
out vec4 color;
void main() { f(a); color = a; }
