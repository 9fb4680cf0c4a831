// texture2DArrayLod in a vertex shader. EXT_texture_array
// mesa: accept
#version 120
#extension GL_EXT_texture_array : enable
uniform sampler2DArray s;
uniform sampler2DArrayShadow t;
attribute vec4 p;
varying vec4 v;
void main() { v = texture2DArrayLod(s, vec3(p.xy, 1.0), 0.0) + shadow2DArray(t, vec4(0.5)); gl_Position = p; }
