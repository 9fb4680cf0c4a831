// EXT_texture_array has no shadow2DArrayLod. EXT_texture_array
// mesa: reject: 0:8(19): error: no function with name 'shadow2DArrayLod'
#version 120
varying vec4 v;
void main() { gl_FragColor = v; }
