// shadow1DArray with a bias in a fragment shader. EXT_texture_array
// mesa: accept
#version 110
#extension GL_EXT_texture_array : enable
uniform sampler1DArrayShadow s;
uniform vec3 q;
void main() { gl_FragColor = shadow1DArray(s, q, 1.0); }
