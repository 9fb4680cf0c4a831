// `void` calls as the branches of `?:` (GLSL §5.9 "Expressions": the second and third expressions can be any type, as long as their types match)
// mesa: accept
#version 110
uniform bool b;
float x = 0.0;
void f() { x = 0.5; }
void g() { x = 0.25; }
void main() { b ? f() : g(); gl_FragColor = vec4(x); }
