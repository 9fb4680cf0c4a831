// shadow2DArray has no bias form. EXT_texture_array
// mesa: accept
#version 120
#extension GL_EXT_texture_array : enable
uniform sampler2DArrayShadow s;
void main() { gl_FragColor = shadow2DArray(s, vec4(0.5, 0.5, 1.0, 0.5), 1.0); }
