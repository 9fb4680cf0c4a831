// Two output blocks of the same block name in one shader is an error. GLSL 1.50 §4.3.7
// mesa: reject: 0:5(19): error: interface block `V' with type `out' already taken in the current scope
#version 150
out V { vec4 a; } x;
out V { vec4 a; } y;
void main() { x.a = vec4(1.0); y.a = vec4(1.0); gl_Position = vec4(0.0); }
