// A `void` function call passed as an argument to a float parameter (GLSL §4.1.1 "Void")
// mesa: reject: 0:6(35): error: no matching function for call to `g(void)'; candidates are:
#version 120
void f() { }
float g(float x) { return x; }
void main() { gl_FragColor = vec4(g(f())); }
