// shadow1DArrayLod and shadow1DArray in a vertex shader. EXT_texture_array
// mesa: accept
#version 120
varying vec4 v;
void main() { gl_FragColor = v; }
