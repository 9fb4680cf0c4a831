// shadow1DArrayLod in a fragment shader. EXT_texture_array
// mesa: reject: 0:6(30): error: no function with name 'shadow1DArrayLod'
#version 110
#extension GL_EXT_texture_array : enable
uniform sampler1DArrayShadow s;
void main() { gl_FragColor = shadow1DArrayLod(s, vec3(0.5, 1.0, 0.5), 0.0); }
