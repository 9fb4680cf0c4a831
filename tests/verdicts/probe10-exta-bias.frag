// texture1DArray with a bias in a fragment shader. EXT_texture_array
// mesa: accept
#version 110
#extension GL_EXT_texture_array : enable
uniform sampler1DArray s;
void main() { gl_FragColor = texture1DArray(s, vec2(0.5, 1.0), 1.0); }
