// shadow1DArrayLod and shadow1DArray in a vertex shader. EXT_texture_array
// mesa: accept
#version 120
#extension GL_EXT_texture_array : require
uniform sampler1DArrayShadow s;
attribute vec4 a;
varying vec4 v;
void main() { v = shadow1DArrayLod(s, a.xyz, 0.0) + shadow1DArray(s, a.xyz); gl_Position = a; }
