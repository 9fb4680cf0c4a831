// Vertex output declared and never written, read by the fragment shader (the value is undefined): Mesa's linker decides by the version. GLSL 120 §4.3
// mesa: reject: error: fragment shader varying v not written by vertex shader
#version 120
varying vec4 v;
void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }
