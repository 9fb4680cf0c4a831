// A struct declared in a function's return type (GLSL §4.1.8 "Structures" and §6.1)
// mesa: reject: 0:4(23): error: function `f' has undeclared return type `S'
#version 120
struct S { float a; } f(float x) { return S(x); }
void main() { gl_FragColor = vec4(f(0.5).a); }
