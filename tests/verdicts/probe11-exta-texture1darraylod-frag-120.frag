// texture1DArrayLod is vertex-only. EXT_texture_array
// mesa: reject: 0:7(30): error: no function with name 'texture1DArrayLod'
#version 120
#extension GL_EXT_texture_array : enable
uniform sampler1DArray s;
uniform vec2 q;
void main() { gl_FragColor = texture1DArrayLod(s, q, 0.0); }
