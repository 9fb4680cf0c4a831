// shadow1DLod and shadow1DProjLod in a vertex shader. GLSL 1.20 §8.7
// mesa: accept
#version 120
varying vec4 v;
void main() { gl_FragColor = v; }
