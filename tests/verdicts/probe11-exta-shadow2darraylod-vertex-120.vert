// EXT_texture_array has no shadow2DArrayLod. EXT_texture_array
// mesa: reject: 0:8(19): error: no function with name 'shadow2DArrayLod'
#version 120
#extension GL_EXT_texture_array : require
uniform sampler2DArrayShadow s;
attribute vec4 a;
varying vec4 v;
void main() { v = shadow2DArrayLod(s, a, 0.0); gl_Position = a; }
