// shadow1DLod and shadow1DProjLod in a vertex shader. GLSL 1.20 §8.7
// mesa: accept
#version 120
uniform sampler1DShadow s;
attribute vec4 a;
varying vec4 v;
void main() { v = shadow1DLod(s, a.xyz, 1.0) + shadow1DProjLod(s, a, 0.0); gl_Position = a; }
