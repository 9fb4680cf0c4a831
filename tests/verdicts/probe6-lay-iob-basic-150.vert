// An output block matched by an input block of the same block name. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
out V { vec4 a; float f; } vout;
void main() { vout.a = vec4(1.0); vout.f = 0.5; gl_Position = vec4(0.0); }
