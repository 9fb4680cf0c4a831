// An output block and a uniform block of the same block name in one shader. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
uniform V { vec4 u; } un;
out V { vec4 a; } vout;
void main() { vout.a = un.u; gl_Position = vec4(0.0); }
