// A uniform block and an input block may share a block name: block names are per interface. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
out V { vec4 v; } vout;
void main() { vout.v = vec4(1.0); gl_Position = vec4(0.0); }
