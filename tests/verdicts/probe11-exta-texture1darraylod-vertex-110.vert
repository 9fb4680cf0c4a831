// texture1DArrayLod in a vertex shader. EXT_texture_array
// mesa: accept
#version 110
#extension GL_EXT_texture_array : require
uniform sampler1DArray s;
attribute vec4 a;
varying vec4 v;
void main() { v = texture1DArrayLod(s, a.xy, 1.0); gl_Position = a; }
