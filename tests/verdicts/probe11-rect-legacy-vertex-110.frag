// texture2DRect and shadow2DRect in a vertex shader. ARB_texture_rectangle
// mesa: accept
#version 110
varying vec4 v;
void main() { gl_FragColor = v; }
