// texture1DArrayLod in a vertex shader. EXT_texture_array
// mesa: accept
#version 110
varying vec4 v;
void main() { gl_FragColor = v; }
