// `return f();` where f is void, in a void function (GLSL §6.4 "Jumps": returning a value from a void function)
// mesa: reject: 0:7(12): error: void functions can only use `return' without a return argument
#version 410
out vec4 c;
float g = 0.0;
void f() { g = 0.5; }
void h() { return f(); }
void main() { h(); c = vec4(g); }
