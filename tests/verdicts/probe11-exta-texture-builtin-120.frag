// the 1.30 texture() does not come with EXT_texture_array in 1.20. EXT_texture_array
// mesa: reject: 0:6(30): error: no function with name 'texture'
#version 120
#extension GL_EXT_texture_array : enable
uniform sampler2DArray s;
void main() { gl_FragColor = texture(s, vec3(0.5)); }
